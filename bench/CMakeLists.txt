# teleop-bench: Google Benchmark over the loop's hot paths, beside reference anchors (KDL's IK solvers).
file(GLOB TELEOP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TELEOP_BENCH_SOURCES)
  add_executable(teleop-bench ${TELEOP_BENCH_SOURCES})
  target_link_libraries(teleop-bench PRIVATE teleop_core teleop_model teleop_hw_sim teleop_hw_rig_sim
    benchmark::benchmark benchmark::benchmark_main PkgConfig::OROCOS_KDL)
  target_compile_definitions(teleop-bench PRIVATE TELEOP_SOURCE_DIR="${TELEOP_SOURCE_DIR}")
  teleop_target_defaults(teleop-bench)
endif()
