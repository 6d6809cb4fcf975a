#include "dtpp/ros/subscriber_handshake.hpp"

#include <sstream>
#include <stdexcept>

#include "dtpp/core/error.hpp"

namespace dtpp {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

std::map<std::string, int> parseSubscriberCounts(const std::string& text,
                                                 const std::string& parameter,
                                                 const ros::NodeHandle& nh) {
  std::map<std::string, int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string topic = trim(item.substr(0, eq));
    int count = 0;
    std::size_t used = 0;
    try {
      if (eq != std::string::npos) count = std::stoi(item.substr(eq + 1), &used);
    } catch (const std::exception&) {
      count = 0;
    }
    if (topic.empty() || eq == std::string::npos || count < 1 ||
        trim(item.substr(eq + 1 + used)).size() > 0)
      throw InputError(ros::this_node::getName(), parameter, item,
                       "each item must be topic=count with count >= 1");
    out[nh.resolveName(topic)] = count;
  }
  return out;
}

SubscriberHandshake loadSubscriberHandshake(const ros::NodeHandle& nh,
                                            const ros::NodeHandle& private_nh) {
  SubscriberHandshake h;
  std::string text;
  private_nh.param<std::string>("wait_for_subscribers", text, "");
  h.expected = parseSubscriberCounts(text, "~wait_for_subscribers", nh);
  private_nh.param("subscriber_timeout", h.timeout, h.timeout);
  if (!(h.timeout >= 0.1 && h.timeout <= 86400.0))
    throw InputError(ros::this_node::getName(), "~subscriber_timeout", std::to_string(h.timeout),
                     "must be in [0.1, 86400] s");
  return h;
}

void waitForSubscribers(const SubscriberHandshake& handshake,
                        const std::vector<ros::Publisher>& publishers) {
  std::vector<std::pair<const ros::Publisher*, int>> waits;
  for (const auto& [topic, count] : handshake.expected) {
    const ros::Publisher* match = nullptr;
    for (const ros::Publisher& p : publishers)
      if (p && p.getTopic() == topic) match = &p;
    if (!match)
      throw InputError(ros::this_node::getName(), "~wait_for_subscribers", topic,
                       "this node publishes no such topic");
    waits.emplace_back(match, count);
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(handshake.timeout);
  for (const auto& [pub, count] : waits) {
    // Polling is fine here: it happens once per process, before the first step.
    while (pub->getNumSubscribers() < static_cast<std::uint32_t>(count)) {
      if (!ros::ok() || ros::WallTime::now() >= deadline) {
        std::ostringstream what;
        what << "waited " << handshake.timeout << " s for " << count << " subscriber(s) of "
             << pub->getTopic() << " (~wait_for_subscribers), " << pub->getNumSubscribers()
             << " connected" << (ros::ok() ? "" : "; ROS shut down");
        throw std::runtime_error(what.str());
      }
      ros::WallDuration(0.01).sleep();
    }
  }
}

}  // namespace dtpp
