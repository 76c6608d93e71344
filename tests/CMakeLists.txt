include(CatchTests)

# `COMMAND ${NSC_REQUIRE} NEED... -- CMD`: runs CMD, or reports the test as Skipped (exit 77,
# with SKIP_RETURN_CODE 77) when a need is not met (tests/support/require.sh lists them).
set(NSC_REQUIRE bash ${CMAKE_CURRENT_SOURCE_DIR}/support/require.sh)

# Sanitizer reports fail the test that triggered them. NSC_GL_CHECK tells require.sh whether
# the tests that need OpenGL can run here.
set(NSC_TEST_ENV "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1"
                 "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
                 "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
                 "NSC_OIIO_MODULE=${CMAKE_BINARY_DIR}/nsc_oiio.so"
                 "NSC_GL_CHECK=$<TARGET_FILE:nsc_gl_check>")
# The end-to-end tests (scripts running the nsc executable) keep ASan and UBSan but not the
# leak check: LeakSanitizer's own tracer crashed (signal 11 in its stop-the-world thread) at
# exit of nsc processes that had loaded OSMesa/llvmpipe, under ctest only and not reproducibly
# outside it. Leaks stay checked by the unit tests, which run the same code in-process
# (seed map included).
set(NSC_E2E_ENV ${NSC_TEST_ENV})
list(TRANSFORM NSC_E2E_ENV REPLACE "detect_leaks=1" "detect_leaks=0")

add_executable(nsc_gl_check support/gl_check.cpp)
target_link_libraries(nsc_gl_check PRIVATE nsc_render nsc_warnings)
# A libOSMesa.so.8 with no entry points, in a folder of its own: "no OpenGL" on demand.
# An nsc_exr.so of "another build", which nsc must refuse (tests/cli/cli_test.sh).
add_library(nsc_stale_exr_module MODULE support/stale_exr_module.cpp)
target_include_directories(nsc_stale_exr_module PRIVATE ${NSC_ROOT})
target_link_libraries(nsc_stale_exr_module PRIVATE nsc_warnings)
set_target_properties(nsc_stale_exr_module PROPERTIES PREFIX "")

add_library(nsc_fake_osmesa SHARED support/fake_osmesa.c)
set_target_properties(nsc_fake_osmesa PROPERTIES OUTPUT_NAME OSMesa VERSION 8 SOVERSION 8
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa)
add_test(NAME suite.skips
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/skip_test.sh $<TARGET_FILE:nsc_gl_check>
                 ${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa $<TARGET_FILE:nsc>)
set_tests_properties(suite.skips PROPERTIES LABELS suite ENVIRONMENT "${NSC_E2E_ENV}")

# Unit tests live beside the code they test (foo_test.cpp next to foo.cpp), one executable per
# library so each can be built and run alone; one ctest per test file (cmake/CatchTests.cmake).
set(NSC_LANG_TESTS ${NSC_ROOT}/lang/lang_test.cpp ${NSC_ROOT}/lang/io/scene_file_test.cpp
    ${NSC_ROOT}/lang/build/atmosphere_test.cpp ${NSC_ROOT}/lang/build/lights_test.cpp
    ${NSC_ROOT}/lang/build/mesh_builder_test.cpp
    ${NSC_ROOT}/lang/build/uv_mapping_test.cpp
    ${NSC_ROOT}/lang/build/transform_inverse_test.cpp ${NSC_ROOT}/lang/build/trim_builder_test.cpp)
set(NSC_RENDER_TESTS
    ${NSC_ROOT}/renderer/accel/bvh_test.cpp
    ${NSC_ROOT}/renderer/atmosphere/atmosphere_test.cpp
    ${NSC_ROOT}/renderer/accuracy/accuracy_test.cpp
    ${NSC_ROOT}/renderer/accuracy/random_patches_test.cpp
    ${NSC_ROOT}/renderer/accuracy/subdivision_reference_test.cpp
    ${NSC_ROOT}/renderer/cameras/cameras_test.cpp
    ${NSC_ROOT}/renderer/farm/farm_test.cpp
    ${NSC_ROOT}/renderer/function/internal_functions_test.cpp
    ${NSC_ROOT}/renderer/image/image_io_test.cpp
    ${NSC_ROOT}/renderer/image/image_read_test.cpp
    ${NSC_ROOT}/renderer/image/png_palette_test.cpp
    ${NSC_ROOT}/renderer/math/math_test.cpp
    ${NSC_ROOT}/renderer/math/polynomial_roots_test.cpp
    ${NSC_ROOT}/renderer/methods/bezier_clip_test.cpp
    ${NSC_ROOT}/renderer/methods/clip_method_test.cpp
    ${NSC_ROOT}/renderer/methods/martin_method_test.cpp
    ${NSC_ROOT}/renderer/lights/lights_test.cpp
    ${NSC_ROOT}/renderer/methods/mesh_method_test.cpp
    ${NSC_ROOT}/renderer/methods/piece_set_test.cpp
    ${NSC_ROOT}/renderer/methods/seedmap/light_seed_map_test.cpp
    ${NSC_ROOT}/renderer/methods/seedmap/seed_map_checks_test.cpp
    ${NSC_ROOT}/renderer/methods/seedmap/seed_rasterizer_test.cpp
    ${NSC_ROOT}/renderer/methods/seedmap/seedmap_method_test.cpp
    ${NSC_ROOT}/renderer/methods/seedmap/seedmap_scaling_test.cpp
    ${NSC_ROOT}/renderer/methods/seedmap/seedmap_trim_test.cpp
    ${NSC_ROOT}/renderer/methods/start_root_test.cpp
    ${NSC_ROOT}/renderer/methods/trim_methods_test.cpp
    ${NSC_ROOT}/renderer/nurbs/basis_test.cpp
    ${NSC_ROOT}/renderer/nurbs/bezier_test.cpp
    ${NSC_ROOT}/renderer/nurbs/primitives_test.cpp
    ${NSC_ROOT}/renderer/nurbs/surface_test.cpp
    ${NSC_ROOT}/renderer/nurbs/tessellate_test.cpp
    ${NSC_ROOT}/renderer/nurbs/trim_test.cpp
    ${NSC_ROOT}/renderer/render/finish_test.cpp
    ${NSC_ROOT}/renderer/render/nurbs_render_test.cpp
    ${NSC_ROOT}/renderer/render/povray_parity_test.cpp
    ${NSC_ROOT}/renderer/render/probe_test.cpp
    ${NSC_ROOT}/renderer/render/render_test.cpp
    ${NSC_ROOT}/renderer/render/antialias_test.cpp
    ${NSC_ROOT}/renderer/render/camera_method_choice_test.cpp
    ${NSC_ROOT}/renderer/render/scene_geometry_test.cpp
    ${NSC_ROOT}/renderer/render/secondary_query_test.cpp
    ${NSC_ROOT}/renderer/render/texture_tree_test.cpp
    ${NSC_ROOT}/renderer/shapes/blob_test.cpp
    ${NSC_ROOT}/renderer/shapes/csg_test.cpp
    ${NSC_ROOT}/renderer/shapes/height_field_test.cpp
    ${NSC_ROOT}/renderer/shapes/julia_fractal_test.cpp
    ${NSC_ROOT}/renderer/shapes/flat_shapes_test.cpp
    ${NSC_ROOT}/renderer/shapes/modified_primitive_test.cpp
    ${NSC_ROOT}/renderer/shapes/poly_test.cpp
    ${NSC_ROOT}/renderer/shapes/prism_test.cpp
    ${NSC_ROOT}/renderer/shapes/isosurface_test.cpp
    ${NSC_ROOT}/renderer/shapes/shapes_test.cpp
    ${NSC_ROOT}/renderer/shapes/superellipsoid_test.cpp
    ${NSC_ROOT}/renderer/shapes/sor_test.cpp
    ${NSC_ROOT}/renderer/shapes/ovus_lemon_test.cpp
    ${NSC_ROOT}/renderer/shapes/sphere_sweep_test.cpp
    ${NSC_ROOT}/renderer/texture/image_map_test.cpp
    ${NSC_ROOT}/renderer/texture/noise_test.cpp
    ${NSC_ROOT}/renderer/texture/normal_test.cpp
    ${NSC_ROOT}/renderer/texture/patterns/slope_test.cpp
    ${NSC_ROOT}/renderer/texture/pattern_value_test.cpp
    ${NSC_ROOT}/renderer/texture/patterns/tiling_pavement_test.cpp
    ${NSC_ROOT}/renderer/texture/uv_mapping_test.cpp
    ${NSC_ROOT}/renderer/validate/validate_test.cpp)
set(NSC_STDLIB_TESTS ${NSC_ROOT}/stdlib/tests/stdlib_test.cpp)
set(NSC_CLI_TESTS ${NSC_ROOT}/renderer/cli/povray_options_test.cpp
    ${NSC_ROOT}/renderer/cli/antialias_options_test.cpp
    ${NSC_ROOT}/renderer/cli/povray_examples_test.cpp)

add_executable(nsc_lang_tests ${NSC_LANG_TESTS})
target_link_libraries(nsc_lang_tests PRIVATE nsc_lang Catch2::Catch2WithMain)
nsc_add_catch_tests(nsc_lang_tests unit.lang SOURCES ${NSC_LANG_TESTS} LABELS unit
                    ENVIRONMENT "${NSC_TEST_ENV}")

add_executable(nsc_render_tests ${NSC_RENDER_TESTS})
# libpng: the POV-Ray parity test reads POV-Ray's PNGs (nsc writes its own with zlib, which
# the image test uses to check the files' structure).
target_link_libraries(nsc_render_tests PRIVATE nsc_render nsc_patterns nsc_image nsc_validate nsc_accuracy nsc_farm
                      PNG::PNG ZLIB::ZLIB OpenMP::OpenMP_CXX Catch2::Catch2WithMain)
add_dependencies(nsc_render_tests nsc_oiio)
target_compile_definitions(nsc_render_tests PRIVATE NSC_SOURCE_DIR="${NSC_ROOT}"
                           NSC_TEST_DATA_DIR="${NSC_ROOT}/tests/data")
nsc_add_catch_tests(nsc_render_tests unit.render SOURCES ${NSC_RENDER_TESTS} LABELS unit
                    ENVIRONMENT "${NSC_TEST_ENV}")

# The command line's words: POV-Ray's switches and INI files translated into nsc's options.
add_executable(nsc_cli_tests ${NSC_CLI_TESTS})
target_link_libraries(nsc_cli_tests PRIVATE nsc_cli_options nsc_warnings Catch2::Catch2WithMain)
target_compile_definitions(nsc_cli_tests PRIVATE NSC_SOURCE_DIR="${NSC_ROOT}")
nsc_add_catch_tests(nsc_cli_tests unit.cli SOURCES ${NSC_CLI_TESTS} LABELS unit
                    ENVIRONMENT "${NSC_TEST_ENV}")

# The stdlib's macros and models evaluated by nsc's own language front end and checked with the
# kernel and OpenSubdiv.
add_executable(nsc_stdlib_tests ${NSC_STDLIB_TESTS})
target_link_libraries(nsc_stdlib_tests PRIVATE nsc_lang nsc_validate nsc_warnings
                      Catch2::Catch2WithMain)
target_compile_definitions(nsc_stdlib_tests PRIVATE NSC_SOURCE_DIR="${NSC_ROOT}"
                           NSC_TEST_DATA_DIR="${NSC_ROOT}/tests/data")
nsc_add_catch_tests(nsc_stdlib_tests unit.stdlib SOURCES ${NSC_STDLIB_TESTS} LABELS unit
                    ENVIRONMENT "${NSC_TEST_ENV}")
# The same macros run by POV-Ray 3.7 itself (the language oracle), patches checked in Python.
add_test(NAME stdlib.povray_check
         COMMAND ${NSC_REQUIRE} povray python3 --
                 sh ${NSC_ROOT}/stdlib/tools/check_stdlib.sh)
set_tests_properties(stdlib.povray_check PROPERTIES LABELS "stdlib;povray" SKIP_RETURN_CODE 77)

# Each tests/<area>/CMakeLists.txt registers its own scene-driven tests.
foreach(area bench cad cli corpus farm fuzz golden hostile image_parity install lang lightmap parity stability style)
    add_subdirectory(${area})
endforeach()
