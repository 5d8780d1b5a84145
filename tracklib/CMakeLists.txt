# trackLib: the sensing layer (C API, C++17 implementation on OpenCV).
add_library(trackLib
  src/common.cpp
  src/module.cpp
  src/timer.c
  src/params.cpp
  src/calib.cpp
  src/utility.cpp
  src/stereo.cpp
  src/stereo_prefilter.cpp
  src/tracker_disparity.cpp
  src/region_match.cpp
  src/filter.cpp
  src/fusion.cpp
  src/locate.cpp
  src/track.cpp
)
add_library(trackLib::trackLib ALIAS trackLib)
target_include_directories(trackLib
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackLib PRIVATE ${OpenCV_LIBS})
target_include_directories(trackLib PRIVATE ${OpenCV_INCLUDE_DIRS})

install(TARGETS trackLib EXPORT trackLibTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tracklib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
