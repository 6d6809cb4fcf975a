#pragma once
// The renderer reads traces with the core reader (one trace schema: core/loop/trace.hpp).
#include "dtpp/core/loop/trace_reader.hpp"
