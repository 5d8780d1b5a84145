/* filter.cpp - (being written) */
