# tests/e2e: the end-to-end promises of hot_demo on rendered scenes, one program per scenario
# (each scene and variant rendered once per program; hot_eval runs the full table).
hot_add_test(test_e2e_evaluate SOURCES test_evaluate.cpp LIBS hotEval)
foreach(scenario typing still waving strokes walking pointing crossing)
  hot_add_test(test_e2e_${scenario} SOURCES test_${scenario}.cpp LIBS hotEval)
endforeach()
