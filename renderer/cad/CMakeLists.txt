# The loader is linked into nsc; nsc_cad.so, which maps OpenCASCADE's toolkits, is loaded only
# by `nsc import` (cad_abi.h), so no other command pays their start-up time and memory.
add_library(nsc_cad_loader STATIC cad_loader.cpp)
target_include_directories(nsc_cad_loader PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_cad_loader PRIVATE nsc_image nsc_warnings ${CMAKE_DL_LIBS})

# The .inc writer is plain C++ (no OpenCASCADE), so its unit test needs no OpenCASCADE either.
add_library(nsc_cad_writer STATIC inc_writer.cpp)
target_include_directories(nsc_cad_writer PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_cad_writer PRIVATE nsc_warnings)

if(OCCT_FOUND)
  add_library(nsc_cad MODULE cad_module.cpp cad_reader.cpp extend_domain.cpp face_patch.cpp)
  target_include_directories(nsc_cad PRIVATE ${NSC_ROOT})
  target_link_libraries(nsc_cad PRIVATE nsc_cad_writer nsc_warnings OCCT::OCCT)
  set_target_properties(nsc_cad PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
else()
  message(STATUS "OpenCASCADE not found: nsc is built without `nsc import` (nsc_cad.so)")
endif()
