// xarm_sim: the MuJoCo xArm behind the same interface as the real driver.
#include <ros/ros.h>

#include "coder/ros/sim_arm_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "xarm_sim");
  try {
    coder::bridge::SimArmServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("xarm_sim cannot start: " << e.what());
    return 1;
  }
  return 0;
}
