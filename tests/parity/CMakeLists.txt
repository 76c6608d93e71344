# Parity with POV-Ray 3.7: every script here must print through `nsc check` exactly the #debug
# text POV-Ray prints for it. POV-Ray is run live as the oracle (installed by the runner through
# cmake/install-deps.sh --test when missing).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME parity.povray
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_parity.py
                 --nsc $<TARGET_FILE:nsc> -j 2)
set_tests_properties(parity.povray PROPERTIES LABELS "parity" TIMEOUT 900
                     ENVIRONMENT "${NSC_E2E_ENV}")
