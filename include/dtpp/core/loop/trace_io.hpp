#pragma once
// JSON forms of the trace (one object per line, JSON Lines) and of the episode summary; the
// formats are documented in README.md ("Trace format", "Summary format").

#include <nlohmann/json.hpp>

#include "dtpp/core/loop/closed_loop.hpp"

namespace dtpp {

nlohmann::json traceStepToJson(const TraceStep& step);
nlohmann::json summaryToJson(const EpisodeSummary& summary);

}  // namespace dtpp
