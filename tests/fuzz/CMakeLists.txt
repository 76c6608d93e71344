# Robustness of the language front end.
#  fuzz.regressions (every build): each file in regressions/ - crashers the fuzzer found and
#    hand-made malformed inputs - goes through `nsc check`, which must exit 0 or 65, in time,
#    without a crash or a sanitizer report.
#  lang_fuzz (only with -DNSC_FUZZ=ON and clang): the libFuzzer target; run_fuzz.sh runs it.
add_test(NAME fuzz.regressions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_regressions.sh $<TARGET_FILE:nsc>
                 ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz.regressions PROPERTIES LABELS "fuzz" TIMEOUT 600
                     ENVIRONMENT "${NSC_E2E_ENV}")

if(NSC_FUZZ)
  add_executable(lang_fuzz lang_fuzz.cpp)
  target_link_libraries(lang_fuzz PRIVATE nsc_lang)
  target_link_options(lang_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(lang_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
