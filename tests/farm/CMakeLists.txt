# Farming: partial renders merged back (tiles_merge_test.sh).
add_test(NAME farm.tiles_merge
         COMMAND ${NSC_REQUIRE} gl -- bash ${CMAKE_CURRENT_SOURCE_DIR}/tiles_merge_test.sh
                 $<TARGET_FILE:nsc> ${NSC_ROOT})
set_tests_properties(farm.tiles_merge PROPERTIES LABELS "cli;farm" SKIP_RETURN_CODE 77
                     ENVIRONMENT "${NSC_E2E_ENV}")
