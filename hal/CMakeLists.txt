# hal: the grabber hardware-abstraction layer (C API), one folder per backend.
add_library(hal
  src/hal.cpp
  src/replay/replay.cpp
  src/template/template.cpp
  src/v4l2/v4l2_system.cpp
  src/v4l2/v4l2_camera.cpp
  src/v4l2/v4l2_backends.cpp
)
add_library(hal::hal ALIAS hal)
target_include_directories(hal
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hal PRIVATE ${OpenCV_LIBS})

install(TARGETS hal EXPORT halTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/hal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
