# tests/hot_demo: the demo's outputs (model stream, pointing, overlay, activity plot).
hot_add_test(test_stream SOURCES test_stream.cpp LIBS hotDemo)
hot_add_test(test_pointing SOURCES test_pointing.cpp LIBS hotDemo)
hot_add_test(test_overlay SOURCES test_overlay.cpp LIBS hotDemo)
hot_add_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE HOT_DEMO_EXE="$<TARGET_FILE:hot_demo>")
add_dependencies(test_cli hot_demo)
