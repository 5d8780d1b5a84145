# apps/hot_stereo: full-frame disparity of a rectified pair into a 16-bit PNG (disparity x 16), with the matching time.
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
add_executable(hot_stereo main.cpp)
target_include_directories(hot_stereo PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hot_stereo PRIVATE trackLib::trackLib ${OpenCV_LIBS} CLI11::CLI11)
install(TARGETS hot_stereo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
