#pragma once
// A start handshake for a node whose first messages must not be missed: before its first step the
// node waits until the expected number of subscribers is connected to each named topic it
// publishes (a latched topic keeps only each publisher's last message, so a subscriber that
// connects late misses the earlier ones). Used by planner_node before step 0 and by the rostests,
// which then need no start delays. Parameters (private namespace of the node):
//   ~wait_for_subscribers (string, ""): comma-separated "topic=count" items, e.g.
//       "/dtpp/steps=1,/dtpp/markers=1"; empty: no wait.
//   ~subscriber_timeout (double, 120 s, in [0.1, 86400]): the bounded wait; when it runs out the
//       wait throws dtpp::InputError naming the topic and how many subscribers it had.

#include <ros/ros.h>

#include <map>
#include <string>
#include <vector>

namespace dtpp {

struct SubscriberHandshake {
  std::map<std::string, int> expected;  ///< resolved topic -> minimum number of subscribers
  double timeout = 120.0;               ///< wall seconds
};

/// Parses "topic=count,topic=count" (count >= 1; topics resolved against `nh`). Throws
/// dtpp::InputError naming `parameter` for a malformed item.
std::map<std::string, int> parseSubscriberCounts(const std::string& text,
                                                 const std::string& parameter,
                                                 const ros::NodeHandle& nh);

/// Reads ~wait_for_subscribers and ~subscriber_timeout from `private_nh` (see above); topics are
/// resolved against `nh`. Throws dtpp::InputError for a bad value.
SubscriberHandshake loadSubscriberHandshake(const ros::NodeHandle& nh,
                                            const ros::NodeHandle& private_nh);

/// Blocks (wall clock) until every topic of `handshake.expected` has at least its count of
/// subscribers on the matching publisher of `publishers`. Needs no spinning (roscpp connects
/// subscribers on its own threads). Returns at once when nothing is expected. Throws
/// dtpp::InputError when an expected topic is none of `publishers`, and std::runtime_error
/// ("waited N s for M subscriber(s) of TOPIC, K connected") when the time-out runs out or ROS
/// shuts down first.
void waitForSubscribers(const SubscriberHandshake& handshake,
                        const std::vector<ros::Publisher>& publishers);

}  // namespace dtpp
