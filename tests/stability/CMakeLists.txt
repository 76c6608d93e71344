# The stability suite (issue 7): one scene per failure mode of docs/method.md §4. Each case is
# its own test, so a failure names the case: the complete seedmap path must have zero failures,
# every other method at most the rate recorded in recorded_rates.csv. `nsc bench --stability`
# renders the case with every method and compares each with the clip reference.
file(GLOB NSC_STABILITY_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.nsc)
foreach(case_file ${NSC_STABILITY_CASES})
  get_filename_component(case_name ${case_file} NAME_WE)
  add_test(NAME stability.${case_name}
           COMMAND ${NSC_REQUIRE} gl -- $<TARGET_FILE:nsc> bench --stability ${case_file}
                   --check ${CMAKE_CURRENT_SOURCE_DIR}/recorded_rates.csv)
  set_tests_properties(stability.${case_name} PROPERTIES LABELS "stability" SKIP_RETURN_CODE 77
                       ENVIRONMENT "${NSC_E2E_ENV}")
endforeach()

# The check itself must be able to fail: a tightened recorded file, a missing row and a broken
# file are each rejected.
add_test(NAME stability.check_detects_regression
         COMMAND ${NSC_REQUIRE} gl -- bash ${CMAKE_CURRENT_SOURCE_DIR}/check_detects_regression.sh $<TARGET_FILE:nsc>
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(stability.check_detects_regression PROPERTIES LABELS "stability" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")

# The seedmap path's "zero failures" must not be an artefact of one resolution: the whole suite
# again at 320 x 240 (a review found two false hits there before Newton's acceptance was
# tightened to 1e-9 of the diagonal).
add_test(NAME stability.seedmap_320x240
         COMMAND ${NSC_REQUIRE} gl -- $<TARGET_FILE:nsc> bench --stability ${CMAKE_CURRENT_SOURCE_DIR}
                 --methods seedmap --width 320 --height 240
                 --check ${CMAKE_CURRENT_SOURCE_DIR}/recorded_rates.csv)
set_tests_properties(stability.seedmap_320x240 PROPERTIES LABELS "stability" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")

# Regression: examples/teapot.nsc at 256 x 256 had one wrong seedmap root at pixel 231,101
# (two overlapping patches; the border check after Newton left a patch skipped the nearer
# one while the seed lay within 2 % of the depth it found). Seedmap must agree with clip there.
add_test(NAME stability.teapot_256x256
         COMMAND ${NSC_REQUIRE} gl -- $<TARGET_FILE:nsc> bench --stability ${NSC_ROOT}/examples/teapot.nsc
                 -I ${NSC_ROOT}/stdlib --methods seedmap --width 256 --height 256
                 --check ${CMAKE_CURRENT_SOURCE_DIR}/recorded_rates.csv)
set_tests_properties(stability.teapot_256x256 PROPERTIES LABELS "stability" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")

# Generated random rational cases (issue 22; renderer/accuracy/random_patches.h): seeds 1-4 at
# 96 x 96 against the subdivision reference, which no method computes. seedmap and clip must
# equal it on every ray; every martin hit must be a root of its ray; martin's and mesh's rates
# are held to the recorded ones (docs/stability.md, "Random rational cases").
add_test(NAME stability.random_rational
         COMMAND ${NSC_REQUIRE} gl -- $<TARGET_FILE:nsc> bench --stability --random 4 --width 96
                 --height 96 --check ${CMAKE_CURRENT_SOURCE_DIR}/recorded_rates.csv)
set_tests_properties(stability.random_rational PROPERTIES LABELS "stability" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")
