# Shadow-ray seed maps (renderer/methods/seedmap/light_seed_map.h) change no pixel: every
# example and stability case, light maps against clip shadows, byte for byte.
add_test(NAME lightmap.images_equal_clip
         COMMAND ${NSC_REQUIRE} gl python3 -- python3 ${CMAKE_CURRENT_SOURCE_DIR}/shadow_map_equality.py
                 $<TARGET_FILE:nsc> ${NSC_ROOT})
set_tests_properties(lightmap.images_equal_clip PROPERTIES LABELS "lightmap" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")
