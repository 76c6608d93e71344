# The command-line words alone (nsc's own and POV-Ray's), without lang or the renderer, so the
# unit tests link them by themselves.
add_library(nsc_cli_options STATIC antialias_options.cpp arguments.cpp povray_options.cpp)
target_include_directories(nsc_cli_options PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_cli_options PRIVATE nsc_warnings)

# The nsc executable: the only place that sees both lang and the renderer.
add_executable(nsc
               bench_charts.cpp
               bench_command.cpp
               bench_stability.cpp
               stability_random.cpp
               check_command.cpp
               farm_command.cpp
               farm_job.cpp
               farm_part.cpp
               farm_slurm.cpp
               merge_command.cpp
               frame_output.cpp
               golden_cases.cpp
               import_command.cpp
               image_scene_queries.cpp
               install_paths.cpp
               main.cpp
               memory_limit.cpp
               probe_command.cpp
               progress.cpp
               render_command.cpp
               scene_options.cpp
               test_command.cpp
               validate_command.cpp)
target_link_libraries(nsc PRIVATE nsc_cli_options nsc_lang nsc_render nsc_osd_loader nsc_cad_loader nsc_accuracy nsc_image nsc_farm nsc_warnings)
target_compile_definitions(nsc PRIVATE NSC_VERSION="${PROJECT_VERSION}"
                           NSC_STDLIB_FROM_BIN="${NSC_STDLIB_FROM_BIN}"
                           NSC_SOURCE_STDLIB_DIR="${NSC_SOURCE_STDLIB_DIR}")
set_target_properties(nsc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(nsc nsc_oiio nsc_osd nsc_exr)
if(TARGET nsc_cad)
  add_dependencies(nsc nsc_cad)
endif()
