# tests/hot_demo: the demo's outputs (model stream, pointing, overlay, activity plot).
hot_add_test(test_stream SOURCES test_stream.cpp LIBS hotDemo)
hot_add_test(test_pointing SOURCES test_pointing.cpp LIBS hotDemo)
hot_add_test(test_overlay SOURCES test_overlay.cpp LIBS hotDemo)
