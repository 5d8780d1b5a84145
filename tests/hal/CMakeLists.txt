# tests/hal: the grabber contract and its backends.
hot_add_test(test_replay SOURCES test_replay.cpp LIBS hal::hal ${OpenCV_LIBS})
