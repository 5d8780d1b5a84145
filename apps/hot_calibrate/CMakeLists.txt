# apps/hot_calibrate: stereo chessboard calibration into calib.yml (CONTRACTS.md section 4).
# hotCalibrate holds the calibration routine so the tests run exactly what the tool runs.
add_library(hotCalibrate STATIC calibrate.cpp)
target_include_directories(hotCalibrate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hotCalibrate PUBLIC trackLib::trackLib ${OpenCV_LIBS})

add_executable(hot_calibrate main.cpp)
target_link_libraries(hot_calibrate PRIVATE hotCalibrate CLI11::CLI11)
install(TARGETS hot_calibrate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
