// test_filter.cpp - (being written)
