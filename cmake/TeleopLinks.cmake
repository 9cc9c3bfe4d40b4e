# Dependencies one way, checked when the build is configured: a target named here must not reach
# (directly or through what it links) the targets listed against it. A link added the wrong way
# (teleopctl on the daemon's app, the DDS client on the daemon's side) stops the configure with
# the path that reaches it.

# The link path from target to forbidden, or "" (depth first over LINK_LIBRARIES and
# INTERFACE_LINK_LIBRARIES of the targets this project defines or imports).
function(teleop_link_path target forbidden out)
  set(stack ${target})
  set(paths ${target})
  set(seen "")
  while(stack)
    list(POP_BACK stack t)
    list(POP_BACK paths path)
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    if(NOT TARGET ${t})
      continue()
    endif()
    get_target_property(type ${t} TYPE)
    set(links "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(direct)
        list(APPEND links ${direct})
      endif()
    endif()
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND links ${iface})
    endif()
    foreach(l IN LISTS links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      if(l STREQUAL forbidden)
        set(${out} "${path} -> ${l}" PARENT_SCOPE)
        return()
      endif()
      list(APPEND stack ${l})
      list(APPEND paths "${path} -> ${l}")
    endforeach()
  endwhile()
  set(${out} "" PARENT_SCOPE)
endfunction()

# teleop_forbid_links(TARGET FORBIDDEN...): a FATAL_ERROR naming the path to the first one reached.
function(teleop_forbid_links target)
  if(NOT TARGET ${target})
    return()
  endif()
  foreach(forbidden IN LISTS ARGN)
    teleop_link_path(${target} ${forbidden} path)
    if(path)
      message(FATAL_ERROR "${target} must not link ${forbidden}: ${path}")
    endif()
  endforeach()
endfunction()

# The layers (docs/development.md): core under everything; the DDS sides on their shared part,
# neither on the other; teleopctl on the client side, io and core only.
teleop_forbid_links(teleop_core teleop_io teleop_hw teleop_model teleop_app)
teleop_forbid_links(teleop_dds_common teleop_dds teleop_dds_client teleop_app)
teleop_forbid_links(teleop_dds teleop_dds_client teleop_app)
teleop_forbid_links(teleop_dds_client teleop_dds teleop_app teleop_hw teleop_model)
teleop_forbid_links(teleopctl teleop_app teleop_dds teleop_hw teleop_model yaml-cpp::yaml-cpp
  yaml-cpp PkgConfig::URDFDOM)
