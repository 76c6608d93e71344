# OpenCASCADE (Debian's libocct-*-dev 7.6) for `nsc import` and its oracle tests. We find the
# headers and the toolkits ourselves: the shipped OpenCASCADEConfig.cmake names every toolkit,
# including the Draw ones whose development links Debian does not ship.
set(OCCT_TOOLKITS TKXDESTEP TKXDEIGES TKSTEP TKIGES TKXSBase TKXCAF TKLCAF TKCAF TKCDF
    TKTopAlgo TKBRep TKG3d TKG2d TKGeomBase TKGeomAlgo TKMath TKernel)
find_path(OCCT_INCLUDE_DIR Standard.hxx PATH_SUFFIXES opencascade)
set(OCCT_LIBRARIES)
set(OCCT_MISSING)
foreach(tk ${OCCT_TOOLKITS})
  find_library(OCCT_${tk}_LIBRARY ${tk})
  if(OCCT_${tk}_LIBRARY)
    list(APPEND OCCT_LIBRARIES ${OCCT_${tk}_LIBRARY})
  else()
    list(APPEND OCCT_MISSING ${tk})
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OCCT REQUIRED_VARS OCCT_INCLUDE_DIR OCCT_LIBRARIES
                                  REASON_FAILURE_MESSAGE "missing toolkits: ${OCCT_MISSING}")
if(OCCT_FOUND AND OCCT_MISSING)
  set(OCCT_FOUND FALSE)
endif()
if(OCCT_FOUND AND NOT TARGET OCCT::OCCT)
  add_library(OCCT::OCCT INTERFACE IMPORTED)
  set_target_properties(OCCT::OCCT PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${OCCT_INCLUDE_DIR}
                        INTERFACE_LINK_LIBRARIES "${OCCT_LIBRARIES}")
endif()
