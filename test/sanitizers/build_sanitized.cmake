# Configures and builds one sanitized copy of the project (cmake -P, run by the ctest fixture
# sanitizer.<name>.build): SOURCE_DIR into BUILD_DIR with FLAGS on every C and C++ file, only
# TARGETS (a ;-list, passed with | between them), JOBS at once. The first run configures; a
# rerun builds incrementally. Prints the build's wall time, so the log says what it cost.
foreach(v SOURCE_DIR BUILD_DIR FLAGS TARGETS JOBS GENERATOR CXX C)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "build_sanitized.cmake: ${v} is not set")
  endif()
endforeach()
string(REPLACE "|" ";" TARGETS "${TARGETS}")
set(launcher)
if(DEFINED LAUNCHER AND NOT LAUNCHER STREQUAL "")
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER})
endif()
# The top CMakeLists makes warnings errors when CI is set; not for this copy (see below).
unset(ENV{CI})
string(TIMESTAMP t0 "%s")
if(NOT EXISTS ${BUILD_DIR}/CMakeCache.txt)
  # -O1 -g1: a third of -O2 -g's compile time under UBSan, and line numbers in every report.
  # No NDEBUG: assertions stay on. Warnings are the release build's business (GCC warns
  # differently with instrumentation), so they are not errors here. No bench (not a test).
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR} -G ${GENERATOR}
            -DCMAKE_BUILD_TYPE=Sanitized -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_C_COMPILER=${C}
            "-DCMAKE_CXX_FLAGS=-O1 -g1 ${FLAGS}" "-DCMAKE_C_FLAGS=-O1 -g1 ${FLAGS}"
            "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}" "-DCMAKE_SHARED_LINKER_FLAGS=${FLAGS}"
            -DTELEOP_WARNINGS_AS_ERRORS=OFF -DTELEOP_BUILD_BENCH=OFF ${launcher}
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring ${BUILD_DIR} failed (${rc})")
  endif()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} -j ${JOBS} --target ${TARGETS}
                RESULT_VARIABLE rc)
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
message(STATUS "sanitized build ${BUILD_DIR}: ${seconds} s")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building ${BUILD_DIR} failed (${rc})")
endif()
