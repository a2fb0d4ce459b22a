// teleop: an Xbox controller drives the arm (deadman held) and marks episodes.
#include <ros/ros.h>

#include "coder/ros/teleop_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "teleop");
  try {
    coder::bridge::TeleopServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("teleop cannot start: " << e.what());
    return 1;
  }
  return 0;
}
