# apps/hot_eval: end-to-end accuracy of the pipeline on rendered scenes (library hotEval for tests/e2e, tool hot_eval).
add_library(hotEval STATIC evaluate.cpp)
target_include_directories(hotEval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hotEval PUBLIC hotDemoPipeline hot::scene)

add_executable(hot_eval main.cpp)
target_link_libraries(hot_eval PRIVATE hotEval CLI11::CLI11)
