// test_params.cpp - (being written)
