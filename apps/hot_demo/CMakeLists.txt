# apps/hot_demo: the whole pipeline on recorded or live stereo, and its outputs.
# hotDemo holds the output side (stream, overlay, plot, pointing) so tests can drive it.
add_library(hotDemo STATIC
  stream.cpp
  overlay.cpp
  activity_plot.cpp
  pointing.cpp
)
target_include_directories(hotDemo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hotDemo PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS})

# The pipeline glue (trackLib + hmLib -> FrameReport) and the program.
add_library(hotDemoPipeline STATIC pipeline.cpp)
target_link_libraries(hotDemoPipeline PUBLIC hotDemo hmLib::hmLib trackLib::trackLib)

add_executable(hot_demo main.cpp)
target_link_libraries(hot_demo PRIVATE hotDemoPipeline hal::hal CLI11::CLI11)
install(TARGETS hot_demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
