# Farming: partial renders merged back (tiles_merge_test.sh).
add_test(NAME farm.tiles_merge
         COMMAND ${NSC_REQUIRE} gl -- bash ${CMAKE_CURRENT_SOURCE_DIR}/tiles_merge_test.sh
                 $<TARGET_FILE:nsc> ${NSC_ROOT})
set_tests_properties(farm.tiles_merge PROPERTIES LABELS "cli;farm" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")
# A one-node Slurm cluster on localhost running nsc farm (slurm_test.sh); skipped (77) without
# root or passwordless sudo.
add_test(NAME farm.slurm
         COMMAND ${NSC_REQUIRE} gl python3 -- bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
                 $<TARGET_FILE:nsc> ${NSC_ROOT})
set_tests_properties(farm.slurm PROPERTIES LABELS "farm;slurm" SKIP_RETURN_CODE 77 TIMEOUT 120
                     ENVIRONMENT "${NSC_E2E_ENV}")
add_test(NAME farm.local
         COMMAND ${NSC_REQUIRE} gl -- bash ${CMAKE_CURRENT_SOURCE_DIR}/local_test.sh
                 $<TARGET_FILE:nsc>)
set_tests_properties(farm.local PROPERTIES LABELS "cli;farm" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")
