# Sanitized copies of the project, built and run by the release ctest itself (CI runs only
# `ctest --preset release`): for each, a fixture test sanitizer.<name>.build configures and
# builds <build>/sanitizers/<name> (the same sources, FLAGS on every file) for TARGETS only, and
# sanitizer.<name>.run runs the tests of that build that match TESTS (minus EXCLUDE) with its own
# ctest, both under WRAPPER if given (personality flags such as setarch -R are inherited by
# every process below it, the test binaries' discovery at build time included). Both take the machine's two cores (PROCESSORS 2: nothing runs beside them). What each
# covers and leaves out, and what it costs: docs/development.md, Sanitizers.
function(teleop_sanitizer_run name)
  cmake_parse_arguments(A "" "FLAGS;TESTS;EXCLUDE;TIMEOUT;WRAPPER" "TARGETS;ENVIRONMENT" ${ARGN})
  set(dir ${CMAKE_BINARY_DIR}/sanitizers/${name})
  string(REPLACE ";" "|" targets "${A_TARGETS}")
  set(launcher "${CMAKE_CXX_COMPILER_LAUNCHER}")
  if(launcher STREQUAL "" AND DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
    set(launcher "$ENV{CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
  add_test(NAME sanitizer.${name}.build
    COMMAND ${A_WRAPPER} ${CMAKE_COMMAND} -DSOURCE_DIR=${TELEOP_SOURCE_DIR} -DBUILD_DIR=${dir}
            "-DFLAGS=${A_FLAGS}" "-DTARGETS=${targets}" -DJOBS=2 "-DGENERATOR=${CMAKE_GENERATOR}"
            -DCXX=${CMAKE_CXX_COMPILER} -DC=${CMAKE_C_COMPILER} "-DLAUNCHER=${launcher}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/build_sanitized.cmake)
  set_tests_properties(sanitizer.${name}.build PROPERTIES
    FIXTURES_SETUP sanitizer_${name} PROCESSORS 2 TIMEOUT 1800 LABELS sanitizer)
  set(run ${A_WRAPPER} ${CMAKE_CTEST_COMMAND} --test-dir ${dir} -j2 --output-on-failure --timeout 300
          --no-tests=error -R "${A_TESTS}")
  if(A_EXCLUDE)
    list(APPEND run -E "${A_EXCLUDE}")
  endif()
  add_test(NAME sanitizer.${name}.run COMMAND ${run})
  set_tests_properties(sanitizer.${name}.run PROPERTIES
    FIXTURES_REQUIRED sanitizer_${name} PROCESSORS 2 TIMEOUT ${A_TIMEOUT} LABELS sanitizer
    ENVIRONMENT "${A_ENVIRONMENT}")
endfunction()
