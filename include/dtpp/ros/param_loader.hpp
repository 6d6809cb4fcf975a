#pragma once
// Reads private node parameters with clear errors: every failure names the node, the parameter
// and the value, and is reported as dtpp::InputError (the node exits with status 2).

#include <ros/ros.h>

#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp {

class ParamLoader {
 public:
  explicit ParamLoader(ros::NodeHandle& private_nh) : nh_(private_nh) {}

  std::string requiredString(const std::string& name) const {
    std::string v;
    if (!nh_.getParam(name, v) || v.empty()) fail(name, "", "required parameter is missing");
    return v;
  }
  int requiredInt(const std::string& name) const {
    int v = 0;
    if (!nh_.getParam(name, v)) fail(name, text(name), "required integer parameter is missing");
    return v;
  }
  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    if (!nh_.hasParam(name)) return fallback;
    T v;
    if (!nh_.getParam(name, v)) fail(name, text(name), "has the wrong type");
    return v;
  }
  double getInRange(const std::string& name, double fallback, double lo, double hi) const {
    const double v = get<double>(name, fallback);
    if (!(v >= lo && v <= hi))
      fail(name, std::to_string(v),
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  [[noreturn]] void fail(const std::string& name, const std::string& value,
                         const std::string& what) const {
    throw InputError(ros::this_node::getName(), "~" + name, value, what);
  }

 private:
  std::string text(const std::string& name) const {
    XmlRpc::XmlRpcValue v;
    return nh_.getParam(name, v) ? v.toXml() : "";
  }
  ros::NodeHandle& nh_;
};

}  // namespace dtpp
