#pragma once
// Reader of dtpp_run's trace (JSON Lines, one object per time t; schema in trace.hpp, format in
// docs/render.md and README "Traces"). Only the fields the renderer draws are required; the others
// are read when present and type-checked.

#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/loop/trace.hpp"

namespace dtpp {

/// Reads a trace file. Throws InputError("FILE:LINE", field, value, what) for unreadable files,
/// invalid JSON, missing or mistyped fields and non-increasing t; an empty trace is an error.
Trace loadTrace(const std::string& path);
/// Same from text; `source_name` is used in error messages.
Trace parseTrace(const std::string& jsonl, const std::string& source_name);

}  // namespace dtpp
