/* track.cpp - (being written) */
