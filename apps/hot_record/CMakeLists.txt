# hot_record: records a stereo camera into the recorded-sequence format; the writer is a library so tests can drive it.
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()

add_library(hot_record_core STATIC recorder.cpp)
target_include_directories(hot_record_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hot_record_core PUBLIC hal::hal PRIVATE ${OpenCV_LIBS})

add_executable(hot_record main.cpp)
target_link_libraries(hot_record PRIVATE hot_record_core hal::hal CLI11::CLI11)
install(TARGETS hot_record RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
