/* params.cpp - (being written) */
