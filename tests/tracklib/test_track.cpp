// test_track.cpp - (being written)
