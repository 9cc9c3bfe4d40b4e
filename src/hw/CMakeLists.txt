# hw: the device interfaces (include/teleop/hw/*.hpp), the Hardware that owns the devices, and
# the factory that builds them from a DeviceSpec: target teleop_hw.
#
# Each driver is a folder here with a target of its own, teleop_hw_<driver>, and its headers in
# include/teleop/hw/<driver>/. Adding one (dynamixel, ati): create src/hw/<driver>/ with a
# CMakeLists.txt like sim/'s, add its name below, its parameters to hw/device_spec.hpp and its
# case to device_factory.cpp. Only teleop_hw links the drivers; the app never includes their
# headers.
set(TELEOP_HW_DRIVERS sim dynamixel ati)
foreach(driver IN LISTS TELEOP_HW_DRIVERS)
  add_subdirectory(${driver})
endforeach()
list(TRANSFORM TELEOP_HW_DRIVERS PREPEND teleop_hw_ OUTPUT_VARIABLE TELEOP_HW_DRIVER_TARGETS)

# The simulated rig (rig-sim's library) speaks the drivers' protocols from the devices' side.
add_subdirectory(rig_sim)

teleop_library(teleop_hw SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  PUBLIC teleop_core PRIVATE ${TELEOP_HW_DRIVER_TARGETS})
