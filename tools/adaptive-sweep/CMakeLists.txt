# adaptive-sweep: the stability region of the sampled adaptive backlash law on the plant's joint
# model (a Markdown table); it runs hw/sim's single-joint bench.
add_executable(adaptive-sweep main.cpp)
target_link_libraries(adaptive-sweep PRIVATE teleop_hw_sim teleop_core CLI11::CLI11)
teleop_target_defaults(adaptive-sweep)
