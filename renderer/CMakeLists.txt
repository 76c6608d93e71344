# The scene description: plain data, the only renderer header `lang` may include.
add_library(nsc_scene INTERFACE)
target_include_directories(nsc_scene INTERFACE ${NSC_ROOT})
target_link_libraries(nsc_scene INTERFACE glm::glm)

# Image files. PNG and EXR writers are linked into nsc directly (zlib and OpenEXR load in
# milliseconds); OpenImageIO (hundreds of libraries, ~0.3 s before main) lives in a module
# that is loaded only for comparisons and other formats.
add_library(nsc_image STATIC
            image/atomic_file.cpp
            image/executable_folder.cpp
            image/exr_writer.cpp
            image/image_data.cpp
            image/image_io.cpp
            image/oiio_loader.cpp
            image/png_writer.cpp)
target_include_directories(nsc_image PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_image PUBLIC nsc_warnings PRIVATE ZLIB::ZLIB PkgConfig::OPENEXR Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(nsc_image PRIVATE NSC_MODULE_FROM_BIN="${NSC_MODULE_FROM_BIN}")

add_library(nsc_oiio MODULE image/oiio_module.cpp)
target_include_directories(nsc_oiio PRIVATE ${NSC_ROOT})
target_link_libraries(nsc_oiio PRIVATE nsc_warnings PkgConfig::OIIO)
set_target_properties(nsc_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The renderer proper: geometry, NURBS kernel, acceleration, intersection methods, shading.
add_library(nsc_render STATIC
            math/roots.cpp
            math/transform.cpp
            shapes/box.cpp
            shapes/cone.cpp
            shapes/csg.cpp
            shapes/mesh.cpp
            shapes/nurbs_primitive.cpp
            shapes/plane.cpp
            shapes/quadric.cpp
            shapes/shape.cpp
            shapes/shape_factory.cpp
            shapes/sphere.cpp
            shapes/torus.cpp
            shapes/triangle.cpp
            accel/bvh.cpp
            nurbs/basis.cpp
            nurbs/bezier.cpp
            nurbs/primitives.cpp
            nurbs/surface.cpp
            nurbs/tessellate.cpp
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
            methods/seedmap/seedmap_method.cpp
            methods/start_root.cpp
            render/camera.cpp
            render/integrator.cpp
            render/probe.cpp
            render/render.cpp
            render/resident_memory.cpp
            render/sampler.cpp
            render/scene_geometry.cpp
            render/shading.cpp)
target_include_directories(nsc_render PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_render PUBLIC nsc_scene nsc_warnings Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(nsc_render PUBLIC GLM_ENABLE_EXPERIMENTAL)

# OpenSubdiv validation (renderer/validate/): our evaluation against OpenSubdiv's limit surface,
# and limit-projected reference meshes for `nsc validate`. Kept out of nsc_render so only the
# tools and tests that validate pay for libosdCPU.
add_library(nsc_validate STATIC validate/osd_net.cpp validate/validate.cpp)
target_include_directories(nsc_validate PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_validate PUBLIC nsc_render PRIVATE nsc_warnings OpenSubdiv::osdCPU)

# Accuracy measurement (renderer/accuracy/): renders with per-pixel hits, the polished clip
# reference, and the comparison `nsc bench` and the stability suite report. Built on the public
# render interface plus the NURBS kernel; only the tools and tests that measure link it.
add_library(nsc_accuracy STATIC accuracy/accuracy.cpp)
target_include_directories(nsc_accuracy PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_accuracy PUBLIC nsc_render PRIVATE nsc_warnings)
