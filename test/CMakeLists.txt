# Core tests also load the shipped URDFs, so they test the code with the real geometry.
teleop_test(teleop_core_tests  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp  LIBS teleop_core teleop_model)
teleop_test(teleop_model_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp LIBS teleop_model)
teleop_test(teleop_hw_tests    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hw/*.cpp    LIBS teleop_hw_sim teleop_model)
teleop_test(teleop_io_tests    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp    LIBS teleop_io)
teleop_test(teleop_app_tests   SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp   LIBS teleop_app)
# End-to-end: the built executables, run as a user would.
teleop_test(teleop_e2e_tests   SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp   LIBS teleop_core)
