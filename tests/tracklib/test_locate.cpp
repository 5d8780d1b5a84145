// test_locate.cpp - (being written)
