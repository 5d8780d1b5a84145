/* stereo.cpp - (being written) */
