#pragma once
// Parsing untrusted JSON: nesting is bounded while parsing (nlohmann's parser callback sees every
// object and array start with its depth, before anything recurses over the document), duplicate
// object keys are refused instead of silently keeping one, and error messages show values
// without dumping arbitrarily large or deep documents. Header-only (nlohmann_json is).

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "dtpp/core/error.hpp"
#include "dtpp/core/input_limits.hpp"

namespace dtpp {

/// A short text for `value` in an error message: its JSON, cut to 80 characters. Only for values
/// of a document read by parseJsonBounded (whose nesting is bounded, so dump() cannot recurse
/// deeply).
inline std::string jsonValueText(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 80) text = text.substr(0, 80) + "...";
  return text;
}

/// Parses `text` (one JSON document). Throws InputError(source, "(document)", ...) for invalid
/// JSON, nesting deeper than `max_depth` arrays/objects, or an object with a repeated key.
inline nlohmann::json parseJsonBounded(const std::string& text, const std::string& source,
                                       int max_depth = limits::kJsonDepth) {
  using nlohmann::json;
  std::vector<std::set<std::string>> keys;  // the keys seen in each open object
  const json::parser_callback_t check = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= max_depth)
          throw InputError(source, "(document)", "depth " + std::to_string(depth + 1),
                           "JSON nested deeper than the limit of " + std::to_string(max_depth));
        if (event == json::parse_event_t::object_start) keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case json::parse_event_t::key:
        if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
          throw InputError(source, "(document)", parsed.get<std::string>(),
                           "duplicate key in a JSON object");
        break;
      default:
        break;
    }
    return true;
  };
  try {
    return json::parse(text, check);
  } catch (const json::exception& e) {
    throw InputError(source, "(document)", "", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace dtpp
