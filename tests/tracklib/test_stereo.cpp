// test_stereo.cpp - (being written)
