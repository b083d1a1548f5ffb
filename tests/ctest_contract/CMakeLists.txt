# How tests are judged (issue 16, item 9): by exit code. loong_add_output_test() must fail on a
# crash, an abort or a non-zero exit even when the output matched (CTest's
# PASS_REGULAR_EXPRESSION ignores the exit code), and no CMake file may use that property.
loong_add_output_test(NAME check_output.accepts_match_and_exit_0 MATCH "^ok"
                      COMMAND sh -c "echo ok")
loong_add_output_test(NAME check_output.rejects_crash_after_match MATCH "^ok"
                      COMMAND sh -c "echo ok && kill -SEGV $$")
loong_add_output_test(NAME check_output.rejects_exit_1_after_match MATCH "^ok"
                      COMMAND sh -c "echo ok && exit 1")
loong_add_output_test(NAME check_output.rejects_mismatch MATCH "^ok" COMMAND sh -c "echo no")
set_tests_properties(check_output.rejects_crash_after_match check_output.rejects_exit_1_after_match
                     check_output.rejects_mismatch PROPERTIES WILL_FAIL TRUE)
set_tests_properties(check_output.accepts_match_and_exit_0 check_output.rejects_crash_after_match
                     check_output.rejects_exit_1_after_match check_output.rejects_mismatch
                     PROPERTIES LABELS ctest_contract)

add_test(NAME ctest_contract.no_pass_regular_expression
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/NoPassRegex.cmake)
set_tests_properties(ctest_contract.no_pass_regular_expression PROPERTIES LABELS ctest_contract)
