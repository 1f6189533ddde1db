# make install into a temporary prefix, and an outside program against it.
set(outside_flags "")
if(DMPTK_SANITIZE)
  set(outside_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.outside
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${PROJECT_BINARY_DIR} "${outside_flags}")
set_tests_properties(install.outside PROPERTIES ENVIRONMENT "${DMPTK_TEST_ENV}")
