/* sca_hand.c - the engines the SCA's suites share (sca_hand.h says which). */
#include "sca_hand.h"

sca_t hand_s;
lattice_t hand_want;
#ifndef ANTJAM_NO_RFREE
rfree_t hand_rf;
lattice_t hand_start;
#endif
