# The scene description: plain data, the only renderer header `lang` may include.
add_library(nsc_scene INTERFACE)
target_include_directories(nsc_scene INTERFACE ${NSC_ROOT})
target_link_libraries(nsc_scene INTERFACE glm::glm)

# Image files. PNG and EXR writers are linked into nsc directly (zlib and OpenEXR load in
# milliseconds); OpenImageIO (hundreds of libraries, ~0.3 s before main) lives in a module
# that is loaded only for comparisons and other formats.
file(GLOB NSC_IMAGE_SOURCES CONFIGURE_DEPENDS image/*.cpp)
list(FILTER NSC_IMAGE_SOURCES EXCLUDE REGEX "_test\\.cpp$|oiio_module\\.cpp$")
add_library(nsc_image STATIC ${NSC_IMAGE_SOURCES})
target_include_directories(nsc_image PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_image PUBLIC nsc_warnings PRIVATE ZLIB::ZLIB PkgConfig::OPENEXR Threads::Threads ${CMAKE_DL_LIBS})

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

# OpenSubdiv validation (renderer/validate/): our evaluation against OpenSubdiv's limit surface,
# and limit-projected reference meshes for `nsc validate`. Kept out of nsc_render so only the
# tools and tests that validate pay for libosdCPU.
file(GLOB NSC_VALIDATE_SOURCES CONFIGURE_DEPENDS validate/*.cpp)
list(FILTER NSC_VALIDATE_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(nsc_validate STATIC ${NSC_VALIDATE_SOURCES})
target_include_directories(nsc_validate PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_validate PUBLIC nsc_render PRIVATE nsc_warnings OpenSubdiv::osdCPU)
# renderer/validate/*_test.cpp are globbed into nsc_render_tests (tests/CMakeLists.txt), which is
# created after this directory; link nsc_validate into it once the whole tree is configured.
function(nsc_link_validate_tests)
  if(TARGET nsc_render_tests)
    target_link_libraries(nsc_render_tests PRIVATE nsc_validate)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL nsc_link_validate_tests)

# Accuracy measurement (renderer/evaluation/): renders with per-pixel hits, the polished clip
# reference, and the comparison `nsc bench` and the stability suite report. Built on the public
# render interface plus the NURBS kernel; only the tools and tests that measure link it.
file(GLOB NSC_EVALUATION_SOURCES CONFIGURE_DEPENDS evaluation/*.cpp)
list(FILTER NSC_EVALUATION_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(nsc_evaluation STATIC ${NSC_EVALUATION_SOURCES})
target_include_directories(nsc_evaluation PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_evaluation PUBLIC nsc_render PRIVATE nsc_warnings)
# renderer/evaluation/*_test.cpp are globbed into nsc_render_tests like the validate tests.
function(nsc_link_evaluation_tests)
  if(TARGET nsc_render_tests)
    target_link_libraries(nsc_render_tests PRIVATE nsc_evaluation)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL nsc_link_evaluation_tests)

# stdlib/tests: the stdlib macros and models evaluated by nsc's own language front end and
# checked with the kernel and OpenSubdiv (needs nsc_lang, defined later; CMake resolves the
# name at generation time).
if(BUILD_TESTING)
  include(Catch)
  file(GLOB NSC_STDLIB_TESTS CONFIGURE_DEPENDS ${NSC_ROOT}/stdlib/tests/*_test.cpp)
  add_executable(nsc_stdlib_tests ${NSC_STDLIB_TESTS})
  target_link_libraries(nsc_stdlib_tests PRIVATE nsc_lang nsc_validate nsc_warnings
                        Catch2::Catch2WithMain)
  target_compile_definitions(nsc_stdlib_tests PRIVATE NSC_SOURCE_DIR="${NSC_ROOT}"
                             NSC_SHARED_DIR="${NSC_ROOT}/../shared")
  catch_discover_tests(nsc_stdlib_tests TEST_PREFIX "unit.stdlib." PROPERTIES LABELS unit)
  # The same macros run by POV-Ray 3.7 itself (the language oracle), patches checked in Python.
  find_program(NSC_POVRAY povray)
  find_program(NSC_PYTHON3 python3)
  if(NSC_POVRAY AND NSC_PYTHON3)
    add_test(NAME stdlib.povray_check COMMAND sh ${NSC_ROOT}/stdlib/tools/check_stdlib.sh)
    set_tests_properties(stdlib.povray_check PROPERTIES LABELS stdlib)
  endif()
endif()
