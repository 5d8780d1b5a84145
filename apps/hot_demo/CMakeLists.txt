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
