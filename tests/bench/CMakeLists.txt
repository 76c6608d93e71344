# The language benchmark: a build target, not a test (timings are not pass/fail).
#   cmake --build build --target lang_bench
add_custom_target(lang_bench
                  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lang_bench.sh $<TARGET_FILE:nsc>
                  DEPENDS nsc USES_TERMINAL
                  COMMENT "Timing nsc check on a generated 1 MB, 10,000-object scene")

# NURBS methods' camera-ray benchmark (issue 6): prints figures, judges nothing, so not a test.
#   cmake --build build --target nsc_methods_bench && build/tests/bench/nsc_methods_bench
add_executable(nsc_methods_bench ${CMAKE_CURRENT_SOURCE_DIR}/methods_bench.cpp)
target_link_libraries(nsc_methods_bench PRIVATE nsc_render)
target_compile_definitions(nsc_methods_bench PRIVATE NSC_SHARED_DIR="${NSC_ROOT}/../shared")
