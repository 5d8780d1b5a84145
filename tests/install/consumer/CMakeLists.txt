# An application outside the tree: find_package(hot) and link every library.
cmake_minimum_required(VERSION 3.16)
project(hot_consumer C CXX)
find_package(hot REQUIRED)
add_executable(hot_consumer main.cpp)
target_link_libraries(hot_consumer PRIVATE hmLib::hmLib trackLib::trackLib hal::hal)
