// test_calib.cpp - (being written)
