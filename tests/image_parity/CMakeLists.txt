# Images against POV-Ray 3.7: each scene here, rendered by povray and by nsc, must agree on
# 99 % of its pixels within 4/255. POV-Ray is run live as the oracle; without it Skipped.
add_test(NAME parity.images
         COMMAND ${NSC_REQUIRE} povray povray-includes python3 --
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_image_parity.py --nsc $<TARGET_FILE:nsc> -j 2)
set_tests_properties(parity.images PROPERTIES LABELS "parity;povray" TIMEOUT 900
                     SKIP_RETURN_CODE 77 ENVIRONMENT "${NSC_E2E_ENV}")
# The jittered anti-aliasing scenes (statistical/): POV-Ray's jitter is not nsc's, so only the
# mean difference can match (at most 2/255 per channel).
add_test(NAME parity.images_statistical
         COMMAND ${NSC_REQUIRE} povray povray-includes python3 --
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_image_parity.py --nsc $<TARGET_FILE:nsc>
                 --statistical -j 2)
set_tests_properties(parity.images_statistical PROPERTIES LABELS "parity;povray" TIMEOUT 300
                     SKIP_RETURN_CODE 77 ENVIRONMENT "${NSC_E2E_ENV}")
