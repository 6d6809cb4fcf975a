#pragma once
// Strict typed access to YAML nodes: every error is an InputError naming the file, the dotted field
// path (e.g. "tasks[1].tf") and the offending value.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "dtpp/core/error.hpp"
#include "dtpp/core/grid_world.hpp"

namespace dtpp::detail {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }
  YamlReader child(const std::string& key) const;
  YamlReader item(size_t i) const;
  size_t size() const { return node_.size(); }

  /// Throws unless the node is a map whose keys all belong to `allowed`.
  void expectMap(const std::set<std::string>& allowed) const;
  void expectSequence() const;

  [[noreturn]] void fail(const std::string& what) const;
  std::string text() const;

  int asInt() const;
  double asDouble() const;
  std::string asString() const;
  Cell asCell() const;
  std::vector<double> asDoubles() const;
  std::vector<int> asInts() const;

  int getInt(const std::string& key, int fallback) const;
  double getDouble(const std::string& key, double fallback) const;
  std::string getString(const std::string& key, const std::string& fallback) const;

 private:
  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace dtpp::detail
