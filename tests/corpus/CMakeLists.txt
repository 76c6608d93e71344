# The POV-Ray example corpus: every installed example scene through `nsc check` (a few seconds).
# Fails when a scene that parsed (parse_expected.txt) no longer does, or nsc crashes or hangs.
add_test(NAME corpus.parse
         COMMAND ${NSC_REQUIRE} python3 povray-includes povray-examples --
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.py --nsc $<TARGET_FILE:nsc>
                 --expect ${CMAKE_CURRENT_SOURCE_DIR}/parse_expected.txt --jobs 2)
set_tests_properties(corpus.parse PROPERTIES LABELS "corpus;povray-examples" SKIP_RETURN_CODE 77
                     TIMEOUT 600 ENVIRONMENT "${NSC_E2E_ENV}")
