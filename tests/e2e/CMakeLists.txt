# tests/e2e: the end-to-end promises of hot_demo on rendered scenes, one program per scenario
# (each scene and variant rendered once per program; hot_eval runs the full table), and hot_eval itself.
hot_add_test(test_e2e_evaluate SOURCES test_evaluate.cpp LIBS hotEval)
foreach(scenario typing still waving strokes walking pointing crossing seeds)
  hot_add_test(test_e2e_${scenario} SOURCES test_${scenario}.cpp LIBS hotEval)
endforeach()
hot_add_test(test_eval_cli SOURCES test_eval_cli.cpp)
target_compile_definitions(test_eval_cli PRIVATE HOT_EVAL_EXE="$<TARGET_FILE:hot_eval>")
add_dependencies(test_eval_cli hot_eval)
