// stream.h - the JSON Lines model stream of CONTRACTS.md section 5.
#pragma once

#include "report.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace hot::demo {

// The JSON object of one frame, exactly as CONTRACTS.md section 5 spells it.
nlohmann::ordered_json toJson(const FrameReport &report);

// Writes `report` as one line and flushes, so a reader (or a crash) never
// sees half a frame.
void writeJsonLine(std::ostream &out, const FrameReport &report);

} // namespace hot::demo
