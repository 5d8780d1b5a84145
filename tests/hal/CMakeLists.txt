# tests/hal: the grabber contract and its backends.
# The hal tests also reach the backends' internal classes (hal/src), to check
# the code an open failed with and to plug a scripted device behind V4L2.
set(HAL_INTERNAL_DIR ${PROJECT_SOURCE_DIR}/hal/src)

hot_add_test(test_replay SOURCES test_replay.cpp LIBS hal::hal ${OpenCV_LIBS})
target_include_directories(test_replay PRIVATE ${HAL_INTERNAL_DIR})

hot_add_test(test_template SOURCES test_template.cpp LIBS hal::hal ${OpenCV_LIBS})
target_include_directories(test_template PRIVATE ${HAL_INTERNAL_DIR})

hot_add_test(test_frame_pairer SOURCES test_frame_pairer.cpp LIBS hal::hal)
target_include_directories(test_frame_pairer PRIVATE ${HAL_INTERNAL_DIR})

hot_add_test(test_v4l2 SOURCES test_v4l2.cpp LIBS hal::hal ${OpenCV_LIBS})
target_include_directories(test_v4l2 PRIVATE ${HAL_INTERNAL_DIR})

# hot_record's writer and loop (apps/hot_record), driven by the template and the fake camera.
hot_add_test(test_recorder SOURCES test_recorder.cpp LIBS hot_record_core hal::hal ${OpenCV_LIBS})
target_include_directories(test_recorder PRIVATE ${HAL_INTERNAL_DIR})
target_compile_definitions(test_recorder PRIVATE HOT_RECORD_EXE="$<TARGET_FILE:hot_record>")
add_dependencies(test_recorder hot_record)
