/* locate.cpp - (being written) */
