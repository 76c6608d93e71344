# The scene description: plain data, the only renderer header `lang` may include.
add_library(nsc_scene INTERFACE)
target_include_directories(nsc_scene INTERFACE ${NSC_ROOT})
target_link_libraries(nsc_scene INTERFACE glm::glm)

# User functions (function/): the interpreter of compiled function programs and POV-Ray's
# internal functions. Below both `lang` (which runs functions while parsing, as POV-Ray's
# parser does) and the renderer (isosurfaces, function patterns): pure math on the scene
# description, so linking it joins neither to the other.
add_library(nsc_function STATIC
            function/internal/algebraic_surfaces.cpp
            function/internal/blobs.cpp
            function/internal/coordinates.cpp
            function/internal/helices.cpp
            function/internal/noise_functions.cpp
            function/internal/pattern.cpp
            function/internal/periodic.cpp
            function/internal/plane_curves.cpp
            function/internal/solids.cpp
            function/internal/tori.cpp
            function/internal_functions.cpp
            function/vm.cpp)
target_include_directories(nsc_function PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_function PUBLIC nsc_scene PRIVATE nsc_noise nsc_patterns nsc_warnings)
# The noise functions sum octaves of noise as POV-Ray does, each product and sum rounded apart.
set_source_files_properties(function/internal/noise_functions.cpp PROPERTIES COMPILE_OPTIONS
                            $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# Image files. The PNG writer is linked into nsc (zlib loads in a millisecond); OpenEXR and
# OpenImageIO (hundreds of libraries, ~0.3 s before main) live in modules, loaded on the first
# .exr write (nsc_exr.so) and for comparisons and other formats (nsc_oiio.so).
include(InterfaceStamp)
nsc_interface_stamp(NSC_EXR_STAMP ${CMAKE_CURRENT_SOURCE_DIR}/image/exr_writer.h
                    ${CMAKE_CURRENT_SOURCE_DIR}/image/image_data.h)
add_library(nsc_image STATIC
            image/atomic_file.cpp
            image/executable_folder.cpp
            image/exr_loader.cpp
            image/image_data.cpp
            image/image_decode.cpp
            image/image_io.cpp
            image/image_read.cpp
            image/module_loader.cpp
            image/oiio_loader.cpp
            image/png_palette.cpp
            image/png_writer.cpp)
target_include_directories(nsc_image PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_image PUBLIC nsc_warnings nsc_scene PRIVATE ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(nsc_image PRIVATE NSC_MODULE_FROM_BIN="${NSC_MODULE_FROM_BIN}"
                           NSC_BUILD_ID="${NSC_EXR_STAMP}")

add_library(nsc_exr MODULE image/exr_module.cpp)
target_include_directories(nsc_exr PRIVATE ${NSC_ROOT})
target_link_libraries(nsc_exr PRIVATE nsc_warnings PkgConfig::OPENEXR)
target_compile_definitions(nsc_exr PRIVATE NSC_BUILD_ID="${NSC_EXR_STAMP}")
set_target_properties(nsc_exr PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_library(nsc_oiio MODULE image/oiio_module.cpp)
target_include_directories(nsc_oiio PRIVATE ${NSC_ROOT})
target_link_libraries(nsc_oiio PRIVATE nsc_warnings PkgConfig::OIIO)
set_target_properties(nsc_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# POV-Ray's noise and turbulence (texture/noise.cpp): pure math on GLM, a library of its own
# because the language links it too (vturbulence() is evaluated while parsing, as in POV-Ray).
# No FMA contraction: its values match POV-Ray's only with every product and sum rounded apart.
add_library(nsc_noise STATIC texture/noise.cpp)
target_include_directories(nsc_noise PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_noise PUBLIC glm::glm PRIVATE nsc_warnings)
target_compile_options(nsc_noise PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# Pattern values (texture/pattern_value.cpp, texture/patterns/): POV-Ray's patterns as numbers,
# the one evaluator pigments, normals and `function { pattern { ... } }` share. Below the
# function interpreter, which calls it; compiled without FMA contraction, like the noise, so
# the values round as POV-Ray's do.
add_library(nsc_patterns STATIC
            texture/pattern_value.cpp
            texture/patterns/agate.cpp
            texture/patterns/boxed.cpp
            texture/patterns/bozo.cpp
            texture/patterns/brick.cpp
            texture/patterns/bumps.cpp
            texture/patterns/cell_random.cpp
            texture/patterns/cells.cpp
            texture/patterns/checker_value.cpp
            texture/patterns/crackle.cpp
            texture/patterns/cubic.cpp
            texture/patterns/cylindrical.cpp
            texture/patterns/density_file.cpp
            texture/patterns/dents.cpp
            texture/patterns/gradient.cpp
            texture/patterns/granite.cpp
            texture/patterns/hexagon.cpp
            texture/patterns/julia.cpp
            texture/patterns/leopard.cpp
            texture/patterns/magnet.cpp
            texture/patterns/mandel.cpp
            texture/patterns/marble.cpp
            texture/patterns/noise_patterns.cpp
            texture/patterns/object.cpp
            texture/patterns/onion.cpp
            texture/patterns/planar.cpp
            texture/patterns/quilted.cpp
            texture/patterns/radial.cpp
            texture/patterns/ripples.cpp
            texture/patterns/spherical.cpp
            texture/patterns/spiral.cpp
            texture/patterns/spotted.cpp
            texture/patterns/square.cpp
            texture/patterns/tiling.cpp
            texture/patterns/tiling_penrose.cpp
            texture/patterns/pavement.cpp
            texture/patterns/triangular.cpp
            texture/patterns/wood.cpp
            texture/patterns/wrinkles.cpp
            texture/warps/black_hole.cpp
            texture/warps/cubic.cpp
            texture/warps/cylindrical.cpp
            texture/warps/planar.cpp
            texture/warps/repeat.cpp
            texture/warps/spherical.cpp
            texture/warps/toroidal.cpp
            texture/warps/turbulence.cpp
            texture/warps/warp.cpp)
target_include_directories(nsc_patterns PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_patterns PUBLIC nsc_scene PRIVATE nsc_noise nsc_warnings)
target_compile_options(nsc_patterns PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# The renderer proper: geometry, NURBS kernel, acceleration, intersection methods, shading.
add_library(nsc_render STATIC
            math/polynomial_roots.cpp
            math/roots.cpp
            math/transform.cpp
            shapes/blob.cpp
            shapes/box.cpp
            shapes/cone.cpp
            shapes/height_field.cpp
            shapes/disc.cpp
            shapes/csg.cpp
            shapes/julia_fractal.cpp
            shapes/modified_primitive.cpp
            shapes/lathe.cpp
            shapes/mesh.cpp
            shapes/nurbs_primitive.cpp
            shapes/ovus.cpp
            shapes/lemon.cpp
            shapes/spindle.cpp
            shapes/plane.cpp
            shapes/profile_spline.cpp
            shapes/poly.cpp
            shapes/polygon.cpp
            shapes/prism.cpp
            shapes/contained_by.cpp
            shapes/isosurface.cpp
            shapes/parametric.cpp
            shapes/quadric.cpp
            shapes/shape.cpp
            shapes/shape_factory.cpp
            shapes/sor.cpp
            shapes/sphere.cpp
            shapes/sphere_sweep.cpp
            shapes/superellipsoid.cpp
            shapes/text.cpp
            shapes/torus.cpp
            shapes/triangle.cpp
            texture/normal.cpp
            texture/normals/bump_map.cpp
            texture/normals/bumps.cpp
            texture/normals/dents.cpp
            texture/normals/facets.cpp
            texture/normals/generic.cpp
            texture/normals/quilted.cpp
            texture/normals/ripples.cpp
            texture/normals/waves.cpp
            texture/normals/wrinkles.cpp
            texture/pattern.cpp
            texture/image_map.cpp
            texture/material_map.cpp
            texture/uv_mapping.cpp
            texture/patterns/checker.cpp
            accel/bvh.cpp
            nurbs/basis.cpp
            nurbs/bezier.cpp
            nurbs/primitives.cpp
            nurbs/surface.cpp
            nurbs/tessellate.cpp
            nurbs/trim.cpp
            methods/bezier_clip.cpp
            methods/clip_method.cpp
            methods/martin_method.cpp
            methods/mesh_method.cpp
            methods/nurbs_method.cpp
            methods/piece_set.cpp
            methods/seedmap/camera_projection.cpp
            methods/seedmap/gl_api.cpp
            methods/seedmap/seed_map_checks.cpp
            methods/seedmap/seed_rasterizer.cpp
            methods/seedmap/light_seed_map.cpp
            methods/seedmap/seedmap_method.cpp
            methods/start_root.cpp
            atmosphere/atmosphere.cpp
            atmosphere/fog.cpp
            atmosphere/rainbow.cpp
            atmosphere/sky_sphere.cpp
            cameras/camera.cpp
            cameras/cylinder.cpp
            cameras/fisheye.cpp
            cameras/focal_blur.cpp
            cameras/omnimax.cpp
            cameras/orthographic.cpp
            cameras/panoramic.cpp
            cameras/perspective.cpp
            cameras/spherical.cpp
            cameras/ultra_wide_angle.cpp
            lights/area.cpp
            lights/cylinder.cpp
            lights/lights.cpp
            lights/parallel.cpp
            lights/point.cpp
            lights/spotlight.cpp
            render/dispersion.cpp
            render/finish_light.cpp
            render/finish_reflection.cpp
            render/integrator.cpp
            render/interior_light.cpp
            render/light_sampling.cpp
            render/image_light.cpp
            render/probe.cpp
            render/render.cpp
            render/resident_memory.cpp
            render/sampler.cpp
            render/antialias.cpp
            render/camera_method_choice.cpp
            render/scene_geometry.cpp
            render/scene_queries.cpp
            render/shading.cpp
            render/texture_tree.cpp)
target_include_directories(nsc_render PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_render PUBLIC nsc_scene nsc_function nsc_noise nsc_patterns nsc_warnings
                      Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(nsc_render PUBLIC GLM_ENABLE_EXPERIMENTAL)

# OpenSubdiv validation (renderer/validate/): our evaluation against OpenSubdiv's limit surface,
# and limit-projected reference meshes for `nsc validate`. The tests link nsc_validate; the
# executable loads it as the module nsc_osd.so (osd_module.h), so no other command maps
# libosdCPU and its OpenMP runtime.
nsc_interface_stamp(NSC_OSD_STAMP ${CMAKE_CURRENT_SOURCE_DIR}/validate/osd_module.h
                    ${CMAKE_CURRENT_SOURCE_DIR}/validate/validate.h
                    ${CMAKE_CURRENT_SOURCE_DIR}/validate/osd_net.h
                    ${CMAKE_CURRENT_SOURCE_DIR}/nurbs/surface.h)
add_library(nsc_validate STATIC validate/osd_net.cpp validate/validate.cpp)
target_include_directories(nsc_validate PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_validate PUBLIC nsc_render PRIVATE nsc_warnings OpenSubdiv::osdCPU)

add_library(nsc_osd MODULE validate/osd_module.cpp)
target_link_libraries(nsc_osd PRIVATE nsc_validate nsc_warnings)
target_compile_definitions(nsc_osd PRIVATE NSC_BUILD_ID="${NSC_OSD_STAMP}")
set_target_properties(nsc_osd PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_library(nsc_osd_loader STATIC validate/osd_loader.cpp)
target_include_directories(nsc_osd_loader PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_osd_loader PUBLIC nsc_render PRIVATE nsc_image nsc_warnings ${CMAKE_DL_LIBS})
target_compile_definitions(nsc_osd_loader PRIVATE NSC_BUILD_ID="${NSC_OSD_STAMP}")

# Accuracy measurement (renderer/accuracy/): renders with per-pixel hits, the polished clip
# reference, and the comparison `nsc bench` and the stability suite report. Built on the public
# render interface plus the NURBS kernel; only the tools and tests that measure link it.
add_library(nsc_accuracy STATIC accuracy/accuracy.cpp accuracy/random_patches.cpp
            accuracy/subdivision_reference.cpp accuracy/reference_compare.cpp
            accuracy/shadow_compare.cpp)
target_include_directories(nsc_accuracy PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_accuracy PUBLIC nsc_render PRIVATE nsc_warnings)
# Farming a render out (renderer/farm/): tiles, their sidecars, merging.
add_subdirectory(farm)

# CAD import (cad/): the OpenCASCADE module nsc_cad.so and its loader.
add_subdirectory(cad)
