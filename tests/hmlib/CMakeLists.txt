# tests/hmlib: one test program per hmLib class, on scripted trajectories (no images) and rendered scenes.
hot_add_test(test_hl_timer SOURCES test_timer.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_motion SOURCES test_motion.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_pose SOURCES test_pose.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_activity SOURCES test_activity.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_advisor SOURCES test_advisor.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_object SOURCES test_object.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_human SOURCES test_human.cpp LIBS hmLib::hmLib)
hot_add_test(test_hl_module SOURCES test_module.cpp LIBS hmLib::hmLib hot::scene ${OpenCV_LIBS})
# test_module.cpp also checks an internal rule's arithmetic (module_internal.h).
target_include_directories(test_hl_module PRIVATE ${PROJECT_SOURCE_DIR}/hmlib/src)
hot_add_test(test_hl_config SOURCES test_config.cpp LIBS hmLib::hmLib)
# the module's hand-end rule, compiled in: an internal function on scripted masks
hot_add_test(test_hl_hand_end SOURCES test_hand_end.cpp ${PROJECT_SOURCE_DIR}/hmlib/src/hand_end.cpp LIBS hmLib::hmLib)
target_include_directories(test_hl_hand_end PRIVATE ${PROJECT_SOURCE_DIR}/hmlib/src)
# which accepted localisation candidate wins, compiled in: an internal function on scripted points
hot_add_test(test_hl_candidate_choice SOURCES test_candidate_choice.cpp ${PROJECT_SOURCE_DIR}/hmlib/src/candidate_choice.cpp LIBS hmLib::hmLib)
target_include_directories(test_hl_candidate_choice PRIVATE ${PROJECT_SOURCE_DIR}/hmlib/src)
# the hand end's fill through lazily matched skin (a header template), on random masks
hot_add_test(test_hl_grown_fill SOURCES test_grown_fill.cpp LIBS ${OpenCV_LIBS})
target_include_directories(test_hl_grown_fill PRIVATE ${PROJECT_SOURCE_DIR}/hmlib/src)
