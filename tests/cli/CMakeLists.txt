# End-to-end tests of the nsc executable: exit codes, atomic output, determinism.
add_test(NAME cli.behaviour
         COMMAND ${NSC_REQUIRE} gl python3 povray-includes povray-examples --
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:nsc> ${NSC_ROOT}
                 $<TARGET_FILE:nsc_stale_exr_module>)
add_test(NAME determinism.threads
         COMMAND ${NSC_REQUIRE} gl -- bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:nsc> ${NSC_ROOT})
set_tests_properties(cli.behaviour determinism.threads PROPERTIES
                     LABELS "cli" SKIP_RETURN_CODE 77 ENVIRONMENT "${NSC_E2E_ENV}")
