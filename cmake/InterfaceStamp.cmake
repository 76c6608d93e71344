# nsc_interface_stamp(VAR HEADER...): a stamp of a loadable module's C++ interface, for the
# handshake between the executable and the module (NSC_BUILD_ID): the version and a hash of the
# headers whose types cross it. Deterministic, so packages build reproducibly; an edit to one
# of the headers re-runs the configuration and so changes the stamp on both sides.
function(nsc_interface_stamp var)
  set(text ${PROJECT_VERSION})
  foreach(header ${ARGN})
    file(READ ${header} content)
    string(APPEND text "${content}")
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARGN})
  string(SHA256 hash "${text}")
  string(SUBSTRING ${hash} 0 16 hash)
  set(${var} ${hash} PARENT_SCOPE)
endfunction()
