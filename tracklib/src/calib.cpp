/* calib.cpp - (being written) */
