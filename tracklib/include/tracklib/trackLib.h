/* trackLib.h - umbrella header of trackLib, the H.O.T. sensing layer (C API). */
#ifndef TRACKLIB_TRACKLIB_H
#define TRACKLIB_TRACKLIB_H

#include "tlTypes.h"
#include "tlCommon.h"
#include "tlCalib.h"
#include "tlUtility.h"
#include "tlStereo.h"
#include "tlFilter.h"
#include "tlLocate.h"
#include "tlTrack.h"
#include "tlModule.h"
#include "tlTimer.h"

#endif /* TRACKLIB_TRACKLIB_H */
