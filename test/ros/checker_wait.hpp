#pragma once
// The rostest checkers' one way of waiting: for an event they cannot miss (a record line in a
// file, a latched message), with a time-out scaled by DTPP_TEST_TIME_SCALE. Never a sleep as a
// means of ordering.

#include <ros/ros.h>

#include <functional>

#include "record_check.hpp"

namespace dtpp::test {

/// Spins (ros::spinOnce) and polls `done` every `poll` wall seconds until it returns true or
/// `seconds` * testTimeScale() wall seconds have passed; returns the last value of `done`.
inline bool spinUntil(const std::function<bool()>& done, double seconds, double poll = 0.05) {
  const ros::WallTime deadline =
      ros::WallTime::now() + ros::WallDuration(seconds * testTimeScale());
  while (ros::ok()) {
    ros::spinOnce();
    if (done()) return true;
    if (ros::WallTime::now() >= deadline) break;
    ros::WallDuration(poll).sleep();
  }
  ros::spinOnce();
  return done();
}

}  // namespace dtpp::test
