// test_replay.cpp - (being written)
