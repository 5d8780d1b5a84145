# tests/hmlib: one test program per hmLib class, on scripted trajectories (no images) and rendered scenes.
hot_add_test(test_hl_timer SOURCES test_timer.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_motion SOURCES test_motion.cpp LIBS hmLib::hmLib)
