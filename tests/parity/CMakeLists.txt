# Parity with POV-Ray 3.7: every script here must print through `nsc check` exactly the #debug
# text POV-Ray prints for it. POV-Ray is run live as the oracle; without it the test is Skipped.
add_test(NAME parity.povray
         COMMAND ${NSC_REQUIRE} povray povray-includes python3 --
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_parity.py --nsc $<TARGET_FILE:nsc> -j 2)
set_tests_properties(parity.povray PROPERTIES LABELS "parity;povray" TIMEOUT 900
                     SKIP_RETURN_CODE 77 ENVIRONMENT "${NSC_E2E_ENV}")
