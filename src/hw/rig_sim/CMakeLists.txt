# hw/rig_sim: the simulated rig behind rig-sim (target teleop_hw_rig_sim): X-series motors that
# answer Protocol 2.0 on a pty and a Net F/T that streams RDT on UDP loopback, both fed by one
# plant (hw/sim's cable plant or a script), with injected faults and a record of what each motor
# received. Not a driver of teleop_hw: rig-sim, the driver tests and the bench link it.
teleop_library(teleop_hw_rig_sim SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  PUBLIC teleop_hw_dynamixel teleop_hw_ati teleop_hw_sim)
