# tests/apps_live: the programs end to end on live sources (hot_demo live, hot_record, hot_demo replay).
find_package(nlohmann_json CONFIG REQUIRED)
hot_add_test(test_live_replay SOURCES test_live_replay.cpp
  LIBS hot::scene nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_compile_definitions(test_live_replay PRIVATE
  HOT_DEMO_EXE="$<TARGET_FILE:hot_demo>" HOT_RECORD_EXE="$<TARGET_FILE:hot_record>")
add_dependencies(test_live_replay hot_demo hot_record)
