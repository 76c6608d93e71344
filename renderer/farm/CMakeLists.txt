# Farming a render out: tiles and their sidecars, nsc merge, and the job scripts of nsc farm.
add_library(nsc_farm STATIC json.cpp merge.cpp part.cpp tile_split.cpp)
target_include_directories(nsc_farm PUBLIC ${NSC_ROOT})
target_link_libraries(nsc_farm PUBLIC nsc_image PRIVATE nsc_warnings)
