/// @file hmLib.h - umbrella header of hmLib, the human model, motion and activity layer.
#ifndef HMLIB_HMLIB_H
#define HMLIB_HMLIB_H

#include "hlActivity.h"
#include "hlAdvisor.h"
#include "hlConfig.h"
#include "hlHuman.h"
#include "hlModule.h"
#include "hlMotion.h"
#include "hlObject.h"
#include "hlPose.h"
#include "hlTimer.h"
#include "hlTrackerBackend.h"
#include "hlTypes.h"

#endif // HMLIB_HMLIB_H
