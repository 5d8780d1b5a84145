# tests/tracklib: one test program per trackLib module.
set(TL_LIBS trackLib::trackLib ${OpenCV_LIBS})
hot_add_test(test_stereo SOURCES test_stereo.cpp LIBS ${TL_LIBS})
hot_add_test(test_common SOURCES test_common.cpp LIBS ${TL_LIBS})
hot_add_test(test_calib SOURCES test_calib.cpp LIBS ${TL_LIBS} hotCalibrate)
hot_add_test(test_utility SOURCES test_utility.cpp LIBS ${TL_LIBS})
hot_add_test(test_params SOURCES test_params.cpp LIBS ${TL_LIBS})
hot_add_test(test_filter SOURCES test_filter.cpp LIBS ${TL_LIBS})
hot_add_test(test_fusion SOURCES test_fusion.cpp LIBS ${TL_LIBS})
hot_add_test(test_locate SOURCES test_locate.cpp LIBS ${TL_LIBS})
hot_add_test(test_locate_excluding SOURCES test_locate_excluding.cpp LIBS ${TL_LIBS})
hot_add_test(test_track SOURCES test_track.cpp LIBS ${TL_LIBS})

# The public headers are C: this program is compiled as C99 and calls the API.
add_executable(test_c_api test_c_api.c)
set_target_properties(test_c_api PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_c_api PRIVATE -pedantic)
target_link_libraries(test_c_api PRIVATE trackLib::trackLib hal::hal)
add_test(NAME test_c_api COMMAND test_c_api)
