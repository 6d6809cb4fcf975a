#include "yaml_reader.hpp"

#include <cmath>

namespace dtpp::detail {

YamlReader YamlReader::child(const std::string& key) const {
  const std::string p = path_.empty() ? key : path_ + "." + key;
  if (!has(key)) throw InputError(file_, p, "", "required field is missing");
  return {node_[key], file_, p};
}

YamlReader YamlReader::item(size_t i) const {
  return {node_[i], file_, path_ + "[" + std::to_string(i) + "]"};
}

void YamlReader::expectMap(const std::set<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("expected a mapping with plain keys");
    const std::string key = kv.first.as<std::string>();
    // yaml-cpp keeps both entries of a repeated key and node[key] returns the first: refuse.
    if (!seen.insert(key).second)
      throw InputError(file_, path_.empty() ? key : path_ + "." + key, "", "duplicate key");
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file_, path_.empty() ? key : path_ + "." + key, "",
                       "unknown field (allowed: " + list + ")");
    }
  }
}

void YamlReader::expectSequence() const {
  if (!node_.IsSequence()) fail("expected a list");
}

void YamlReader::fail(const std::string& what) const {
  // The value as one short line: a whole (binary, huge) document must not become the message.
  std::string value = text();
  if (value.size() > 80) value = value.substr(0, 80) + "...";
  for (char& c : value)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  throw InputError(file_, path_, value, what);
}

std::string YamlReader::text() const {
  if (!node_ || node_.IsNull()) return "";
  if (node_.IsScalar()) return node_.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return out.c_str();
}

int YamlReader::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer");
  try {
    return node_.as<int>();
  } catch (const YAML::Exception&) {
    fail("expected an integer");
  }
}

double YamlReader::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number");
  }
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

std::string YamlReader::asString() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

Cell YamlReader::asCell() const {
  if (!node_.IsSequence() || node_.size() != 2) fail("expected a cell [x, y]");
  return {item(0).asInt(), item(1).asInt()};
}

std::vector<double> YamlReader::asDoubles() const {
  expectSequence();
  std::vector<double> out;
  for (size_t i = 0; i < size(); ++i) out.push_back(item(i).asDouble());
  return out;
}

std::vector<int> YamlReader::asInts() const {
  expectSequence();
  std::vector<int> out;
  for (size_t i = 0; i < size(); ++i) out.push_back(item(i).asInt());
  return out;
}

int YamlReader::getInt(const std::string& key, int fallback) const {
  return has(key) ? child(key).asInt() : fallback;
}
double YamlReader::getDouble(const std::string& key, double fallback) const {
  return has(key) ? child(key).asDouble() : fallback;
}
std::string YamlReader::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? child(key).asString() : fallback;
}

}  // namespace dtpp::detail
