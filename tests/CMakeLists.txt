# tests: GoogleTest suites mirroring the library folders; data-driven tests read data/.
include(GoogleTest)

# hot_add_test(NAME SOURCES... LIBS libs...): one test program per module.
function(hot_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${OpenCV_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE HOT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(tracklib)
add_subdirectory(hal)
add_subdirectory(hmlib)
add_subdirectory(apps)
add_subdirectory(hot_demo)
add_subdirectory(apps_live)
add_subdirectory(e2e)
add_subdirectory(install)
