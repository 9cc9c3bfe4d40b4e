# The app's includes point one way: runtime → report → config. A file under config/ that
# includes report or runtime, or one under report/ that includes runtime, fails this test
# (cmake -DSOURCE_DIR=... -P app_layering.cmake), naming the file and the include.
set(bad "")
foreach(layer config report)
  if(layer STREQUAL "config")
    set(above "teleop/app/(report|runtime)/")
  else()
    set(above "teleop/app/runtime/")
  endif()
  file(GLOB_RECURSE files "${SOURCE_DIR}/src/app/${layer}/*"
       "${SOURCE_DIR}/include/teleop/app/${layer}/*")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "#include")
    foreach(line IN LISTS lines)
      if(line MATCHES "${above}")
        string(APPEND bad "  ${f}: ${line}\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "app layering: includes that point up (runtime → report → config):\n${bad}")
endif()
