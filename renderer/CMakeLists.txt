# The scene description: plain data, the only renderer header `lang` may include.
add_library(nsc_scene INTERFACE)
target_include_directories(nsc_scene INTERFACE ${NSC_ROOT})
target_link_libraries(nsc_scene INTERFACE glm::glm)

# Image files. PNG and EXR writers are linked into nsc directly (libpng and OpenEXR load in
# milliseconds); OpenImageIO (hundreds of libraries, ~0.3 s before main) lives in a module
# that is loaded only for comparisons and other formats.
file(GLOB NSC_IMAGE_SOURCES CONFIGURE_DEPENDS image/*.cpp)
list(FILTER NSC_IMAGE_SOURCES EXCLUDE REGEX "_test\\.cpp$|oiio_module\\.cpp$")
add_library(nsc_image STATIC ${NSC_IMAGE_SOURCES})
target_include_directories(nsc_image PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_image PUBLIC nsc_warnings PRIVATE PNG::PNG PkgConfig::OPENEXR ${CMAKE_DL_LIBS})

add_library(nsc_oiio MODULE image/oiio_module.cpp)
target_include_directories(nsc_oiio PRIVATE ${NSC_ROOT})
target_link_libraries(nsc_oiio PRIVATE nsc_warnings PkgConfig::OIIO)
set_target_properties(nsc_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The renderer proper: geometry, NURBS kernel, acceleration, intersection methods, shading.
file(GLOB NSC_RENDER_SOURCES CONFIGURE_DEPENDS
     math/*.cpp shapes/*.cpp accel/*.cpp nurbs/*.cpp methods/*.cpp render/*.cpp)
list(FILTER NSC_RENDER_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(nsc_render STATIC ${NSC_RENDER_SOURCES})
target_include_directories(nsc_render PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_render PUBLIC nsc_scene nsc_warnings OpenMP::OpenMP_CXX Threads::Threads
                      ${CMAKE_DL_LIBS})
target_compile_definitions(nsc_render PUBLIC GLM_ENABLE_EXPERIMENTAL)
