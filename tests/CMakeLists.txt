include(Catch)

# Sanitizer reports fail the test that triggered them.
set(NSC_TEST_ENV "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1"
                 "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
                 "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
                 "NSC_OIIO_MODULE=${CMAKE_BINARY_DIR}/nsc_oiio.so")
# The end-to-end tests (scripts running the nsc executable) keep ASan and UBSan but not the
# leak check: LeakSanitizer's own tracer crashed (signal 11 in its stop-the-world thread) at
# exit of nsc processes that had loaded OSMesa/llvmpipe, under ctest only and not reproducibly
# outside it. Leaks stay checked by the unit tests, which run the same code in-process
# (seed map included).
set(NSC_E2E_ENV ${NSC_TEST_ENV})
list(TRANSFORM NSC_E2E_ENV REPLACE "detect_leaks=1" "detect_leaks=0")

# Unit tests live beside the code they test (foo_test.cpp next to foo.cpp), one executable per
# library so each can be built and run alone.
file(GLOB NSC_LANG_TESTS CONFIGURE_DEPENDS ${NSC_ROOT}/lang/*_test.cpp)
file(GLOB_RECURSE NSC_RENDER_TESTS CONFIGURE_DEPENDS ${NSC_ROOT}/renderer/*_test.cpp)
file(GLOB NSC_UNIT_SUPPORT CONFIGURE_DEPENDS ${NSC_ROOT}/tests/unit/*.cpp)

if(NSC_LANG_TESTS)
  add_executable(nsc_lang_tests ${NSC_LANG_TESTS})
  target_link_libraries(nsc_lang_tests PRIVATE nsc_lang Catch2::Catch2WithMain)
  catch_discover_tests(nsc_lang_tests TEST_PREFIX "unit.lang." PROPERTIES LABELS unit
                       ENVIRONMENT "${NSC_TEST_ENV}")
endif()
if(NSC_RENDER_TESTS)
  add_executable(nsc_render_tests ${NSC_RENDER_TESTS} ${NSC_UNIT_SUPPORT})
  # libpng: the POV-Ray parity test reads POV-Ray's PNGs (nsc writes its own with zlib, which
  # the image test uses to check the files' structure).
  target_link_libraries(nsc_render_tests PRIVATE nsc_render nsc_image PNG::PNG ZLIB::ZLIB Catch2::Catch2WithMain)
  add_dependencies(nsc_render_tests nsc_oiio)
  target_compile_definitions(nsc_render_tests PRIVATE NSC_SOURCE_DIR="${NSC_ROOT}"
                             NSC_SHARED_DIR="${NSC_ROOT}/../shared")
  catch_discover_tests(nsc_render_tests TEST_PREFIX "unit.render." PROPERTIES LABELS unit
                       ENVIRONMENT "${NSC_TEST_ENV}")
endif()

# Each tests/<area>/CMakeLists.txt registers its own scene-driven tests.
file(GLOB NSC_TEST_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(area_list ${NSC_TEST_AREAS})
  get_filename_component(area_dir ${area_list} DIRECTORY)
  add_subdirectory(${area_dir})
endforeach()
