# The bad-input corpus (README.md): one test per tool directory, plus a check that the
# committed binary cases are what make-binary-cases.sh writes.
file(GLOB bad_input_entries LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(tool IN LISTS bad_input_entries)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${tool})
    add_test(NAME bad-input.${tool} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${tool})
    set_tests_properties(bad-input.${tool} PROPERTIES
                         ENVIRONMENT "${DMPTK_TEST_ENV}" LABELS bad-input)
  endif()
endforeach()
add_test(NAME bad-input.binary-cases-current
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make-binary-cases.sh --check)
set_tests_properties(bad-input.binary-cases-current PROPERTIES LABELS bad-input)
