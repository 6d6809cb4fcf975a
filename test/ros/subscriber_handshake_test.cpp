// The start handshake (~wait_for_subscribers, include/dtpp/ros/subscriber_handshake.hpp) against
// a live master: the wait is bounded, its time-out names what it waited for, and it returns once
// every expected subscriber is connected. Subscribers live in this process (roscpp connects them
// intraprocess), so the test knows when each one is connected: it waits for that event (the
// publisher's subscriber count), never for a fixed time.

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>

#include <future>
#include <stdexcept>
#include <string>

#include "checker_wait.hpp"
#include "dtpp/core/error.hpp"
#include "dtpp/ros/subscriber_handshake.hpp"

namespace dtpp {
namespace {

void ignore(const std_msgs::Int32&) {}

// Waits for the event "pub has `count` subscribers" (bounded, scaled by DTPP_TEST_TIME_SCALE).
bool connected(const ros::Publisher& pub, std::uint32_t count) {
  return test::spinUntil([&] { return pub.getNumSubscribers() >= count; }, 30.0, 0.01);
}

std::string thrownBy(const SubscriberHandshake& h, const std::vector<ros::Publisher>& pubs) {
  try {
    waitForSubscribers(h, pubs);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SubscriberHandshake, NothingExpectedReturnsAtOnce) {
  ros::NodeHandle nh;
  const ros::Publisher pub = nh.advertise<std_msgs::Int32>("handshake/unwatched", 1, true);
  EXPECT_NO_THROW(waitForSubscribers(SubscriberHandshake{}, {pub}));
}

TEST(SubscriberHandshake, TimeOutIsBoundedAndNamesWhatItWaitedFor) {
  ros::NodeHandle nh;
  const ros::Publisher pub = nh.advertise<std_msgs::Int32>("handshake/lonely", 1, true);
  SubscriberHandshake h;
  h.expected[pub.getTopic()] = 1;
  h.timeout = 0.3;
  const ros::WallTime start = ros::WallTime::now();
  const std::string what = thrownBy(h, {pub});
  const double waited = (ros::WallTime::now() - start).toSec();
  EXPECT_GE(waited, h.timeout);  // it did wait, for its bound (no upper bound: a busy machine)
  EXPECT_NE(what.find("waited 0.3 s"), std::string::npos) << what;
  EXPECT_NE(what.find("1 subscriber(s) of " + pub.getTopic()), std::string::npos) << what;
  EXPECT_NE(what.find("0 connected"), std::string::npos) << what;
  EXPECT_NE(what.find("~wait_for_subscribers"), std::string::npos) << what;
}

TEST(SubscriberHandshake, AnExpectedTopicThatIsNotPublishedIsAnInputError) {
  ros::NodeHandle nh;
  const ros::Publisher pub = nh.advertise<std_msgs::Int32>("handshake/published", 1, true);
  SubscriberHandshake h;
  h.expected[nh.resolveName("handshake/not_published")] = 1;
  try {
    waitForSubscribers(h, {pub});
    FAIL() << "no error for a topic the node does not publish";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("~wait_for_subscribers"), std::string::npos) << what;
    EXPECT_NE(what.find(nh.resolveName("handshake/not_published")), std::string::npos) << what;
  }
}

// One process is one subscriber per topic for roscpp (a second ros::Subscriber shares the
// connection), so a count of 2 can only be short here: that is what the count check needs.
TEST(SubscriberHandshake, ACountIsAMinimumNumberOfSubscribers) {
  ros::NodeHandle nh;
  const ros::Publisher pub = nh.advertise<std_msgs::Int32>("handshake/counted", 1, true);
  ros::Subscriber sub = nh.subscribe("handshake/counted", 1, ignore);
  ASSERT_TRUE(connected(pub, 1));
  SubscriberHandshake h;
  h.timeout = 0.3;
  h.expected[pub.getTopic()] = 2;
  const std::string what = thrownBy(h, {pub});
  EXPECT_NE(what.find("2 subscriber(s) of " + pub.getTopic()), std::string::npos) << what;
  EXPECT_NE(what.find("1 connected"), std::string::npos) << what;
  h.expected[pub.getTopic()] = 1;
  EXPECT_NO_THROW(waitForSubscribers(h, {pub}));
}

TEST(SubscriberHandshake, WaitsForEveryTopicThenReturns) {
  ros::NodeHandle nh;
  const ros::Publisher a = nh.advertise<std_msgs::Int32>("handshake/a", 1, true);
  const ros::Publisher b = nh.advertise<std_msgs::Int32>("handshake/b", 1, true);
  SubscriberHandshake h;
  h.expected[a.getTopic()] = 1;
  h.expected[b.getTopic()] = 1;
  h.timeout = 0.3;
  // Nothing connected: a time-out naming a topic still short.
  const std::string none = thrownBy(h, {a, b});
  EXPECT_NE(none.find("1 subscriber(s) of " + a.getTopic()), std::string::npos) << none;
  // a connected, b not: still a time-out, now naming b.
  ros::Subscriber a1 = nh.subscribe("handshake/a", 1, ignore);
  ASSERT_TRUE(connected(a, 1));
  const std::string b_missing = thrownBy(h, {a, b});
  EXPECT_NE(b_missing.find("1 subscriber(s) of " + b.getTopic()), std::string::npos) << b_missing;
  EXPECT_NE(b_missing.find("0 connected"), std::string::npos) << b_missing;
  // A waiter started before b's subscriber exists returns once it connects.
  h.timeout = 60.0 * test::testTimeScale();
  std::future<void> waiter = std::async(std::launch::async, [&] { waitForSubscribers(h, {a, b}); });
  ros::Subscriber b1 = nh.subscribe("handshake/b", 1, ignore);
  ASSERT_TRUE(connected(b, 1));
  EXPECT_NO_THROW(waiter.get());
}

}  // namespace
}  // namespace dtpp

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "subscriber_handshake_test");
  ros::NodeHandle keep_node_alive;  // one node for every test
  return RUN_ALL_TESTS();
}
