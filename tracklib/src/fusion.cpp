/* fusion.cpp - (being written) */
