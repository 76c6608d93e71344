# The tree's C++ is formatted by .clang-format (clang-format 14, Debian 12's).
add_test(NAME style.clang_format
         COMMAND ${NSC_REQUIRE} cmd:clang-format cmd:git --
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${NSC_ROOT})
set_tests_properties(style.clang_format PROPERTIES LABELS "style" SKIP_RETURN_CODE 77 TIMEOUT 300)
