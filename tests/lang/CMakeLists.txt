# Language tests: small scene files with their expectations in comments, run by run.py.
# nsc_lang_check is lang alone behind a tiny `check`/`dump` front end, so these tests do not
# need the renderer; when the full nsc binary exists the runner can drive `nsc check` instead.
add_executable(nsc_lang_check check_main.cpp)
target_link_libraries(nsc_lang_check PRIVATE nsc_lang nsc_warnings)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME lang.scripts
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py
                   --check $<TARGET_FILE:nsc_lang_check> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(lang.scripts PROPERTIES LABELS lang ENVIRONMENT "${NSC_E2E_ENV}")
  if(TARGET nsc)
    add_test(NAME lang.scripts.nsc
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py
                     --nsc $<TARGET_FILE:nsc> ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(lang.scripts.nsc PROPERTIES LABELS lang)
  endif()
endif()
