# tests/install: the exported package works for an application outside the tree.
# Not under ASAN: the consumer would need the sanitizer runtime the static libraries expect.
if(NOT ASAN)
add_test(NAME install_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_find_package PROPERTIES TIMEOUT 300)
endif()
