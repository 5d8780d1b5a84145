// test_utility.cpp - (being written)
