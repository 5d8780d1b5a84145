# tests/apps: the programs' libraries (the synthetic scene renderer).
find_package(nlohmann_json CONFIG REQUIRED)
hot_add_test(test_scene SOURCES test_scene.cpp LIBS hot::scene nlohmann_json::nlohmann_json ${OpenCV_LIBS})
