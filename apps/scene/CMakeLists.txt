# apps/scene: the synthetic stereo scene renderer (library hot::scene) and the hot_scene program.
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(hotScene
  src/scene.cpp
  src/person.cpp
  src/sequence.cpp
)
add_library(hot::scene ALIAS hotScene)
# users include "scene/scene.h"
target_include_directories(hotScene
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
         ${OpenCV_INCLUDE_DIRS}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hotScene
  PUBLIC ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)

add_executable(hot_scene hot_scene.cpp)
target_link_libraries(hot_scene PRIVATE hot::scene CLI11::CLI11)

install(TARGETS hot_scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
