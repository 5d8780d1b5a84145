// test_fusion.cpp - (being written)
