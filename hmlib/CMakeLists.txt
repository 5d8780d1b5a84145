# hmLib: the human model, motion and activity layer (C++17 on Eigen), over trackLib's contracts.
add_library(hmLib
  src/types.cpp
  src/timer.cpp
  src/motion.cpp
  src/object.cpp
  src/pose.cpp
  src/activity.cpp
  src/advisor.cpp
  src/human.cpp
  src/backend.cpp
  src/module.cpp
  src/module_locate.cpp
  src/module_rules.cpp
  src/module_far_depth.cpp
  src/module_track_hand.cpp
  src/module_track_head.cpp
  src/module_window.cpp
  src/module_head.cpp
  src/module_hand.cpp
  src/hand_end.cpp
  src/candidate_choice.cpp
  src/config.cpp
)
add_library(hmLib::hmLib ALIAS hmLib)
target_include_directories(hmLib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hmLib PUBLIC trackLib::trackLib Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
target_include_directories(hmLib PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_features(hmLib PUBLIC cxx_std_17)

install(TARGETS hmLib EXPORT hmLibTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/hmlib DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
