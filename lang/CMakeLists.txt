# The scene language, by phase: syntax/ (lexer, parser, AST), eval/ (evaluator, expressions,
# built-ins, blocks), io/ (the files a scene may read), build/ (values to the scene
# description: objects and the shape table, textures, transforms, camera and settings).
# Depends on the scene description, and on nsc_noise: the language needs POV-Ray's noise while
# parsing, as POV-Ray's parser does (vturbulence()).
add_library(nsc_lang STATIC
            build/atmosphere.cpp
            build/builders.cpp
            build/camera.cpp
            build/geometry_limits.cpp
            build/height_field_builder.cpp
            build/lights.cpp
            build/nurbs_builder.cpp
            build/trim_builder.cpp
            build/poly_builder.cpp
            build/blob_builder.cpp
            build/julia_builder.cpp
            build/prism_builder.cpp
            build/sor_builder.cpp
            build/flat_shapes_builder.cpp
            build/ovus_builder.cpp
            build/lemon_builder.cpp
            build/sphere_sweep_builder.cpp
            build/mesh2_builder.cpp
            build/isosurface_builder.cpp
            build/parametric_builder.cpp
            build/objects.cpp
            build/object_modifiers.cpp
            build/normals.cpp
            build/patterns.cpp
            build/shape_table.cpp
            build/text_font.cpp
            build/textures.cpp
            build/tiles_texture.cpp
            build/texture_channel_base.cpp
            build/texture_maps.cpp
            build/finish.cpp
            build/density_file.cpp
            build/image_maps.cpp
            build/object_pattern.cpp
            build/transform_inverse.cpp
            build/transforms.cpp
            build/warps.cpp
            diagnostics.cpp
            dump.cpp
            eval/blocks.cpp
            eval/builtins.cpp
            eval/evaluator.cpp
            eval/expr.cpp
            eval/file_directives.cpp
            eval/functions.cpp
            eval/scene_queries.cpp
            eval/spliced_macros.cpp
            eval/splines.cpp
            functions/function_compiler.cpp
            io/file_access.cpp
            io/scene_file.cpp
            lang.cpp
            memory_budget.cpp
            stack_guard.cpp
            syntax/lexer.cpp
            syntax/macro_tokens.cpp
            syntax/node_pool.cpp
            syntax/parser.cpp
            syntax/reserved_words.cpp)
target_include_directories(nsc_lang PUBLIC ${NSC_ROOT})
# nsc_function: the interpreter of compiled functions, which a scene runs while it is read.
# FreeType reads the fonts of `text` objects (build/text_font.cpp); only the language links it:
# the scene description carries the finished outlines.
target_link_libraries(nsc_lang PUBLIC nsc_scene nsc_function nsc_warnings PRIVATE nsc_noise
                      Freetype::Freetype)
