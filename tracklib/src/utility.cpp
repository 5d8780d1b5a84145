/* utility.cpp - (being written) */
