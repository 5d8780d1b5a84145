/// @file hlConfig.h - overriding hmLib's parameters from a YAML file.
#ifndef HMLIB_HLCONFIG_H
#define HMLIB_HLCONFIG_H

#include "hlHuman.h"
#include "hlModule.h"

#include <string>
#include <vector>

/// Overrides the members of `params` and `moduleParams` (either may be
/// NULL) named in the YAML file at `path` (OpenCV FileStorage YAML). Keys
/// are grouped by section and spelled as the members:
///
///     motion:   { startSpeedCmPerS: 25, minPauseMs: 300 }
///     activity: { activeThreshold: 25 }
///     module:   { armLengthCm: 80 }
///
/// Sections: timer, motion, object, pose, activity, human (the locate
/// delays), module. Other top-level sections are left to their owners
/// (trackLib's tlParamsLoad, the app), so one file can configure every
/// layer; hlSections() lists hmLib's. Missing keys keep their value; an
/// unknown key in one of hmLib's sections, or a value that is not a
/// number, is an error.
/// RETURN true on success; false with a message for a person in `error`
/// (may be NULL), and then nothing is changed.
bool hlParamsLoad(const std::string &path, hlParams *params, hlModuleParams *moduleParams,
                  std::string *error);

/// The top-level section names hlParamsLoad reads.
const std::vector<std::string> &hlSections();

/// One key hlParamsLoad reads: its section, its name and its value in the
/// parameters it was listed from (a switch reads 0 or 1).
struct hlParamKey {
    std::string section;
    std::string name;
    double value;
};

/// Every key hlParamsLoad reads, sorted by section and then by name, with
/// its value in `params` and `moduleParams`
/// (default-constructed: the defaults). docs/CONFIG.md's key table lists
/// them, and a test holds the two together.
std::vector<hlParamKey> hlParamKeys(const hlParams &params = {}, const hlModuleParams &moduleParams = {});

#endif // HMLIB_HLCONFIG_H
