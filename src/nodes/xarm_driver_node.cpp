// xarm_driver: a real UFACTORY xArm behind the same interface as xarm_sim.
#include <ros/ros.h>

#include "coder/ros/xarm_driver_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "xarm_driver");
  try {
    coder::bridge::XarmDriverServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    // Several threads: xarm/stop must be served while a step is moving.
    ros::AsyncSpinner spinner(3);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("xarm_driver cannot start: " << e.what());
    return 1;
  }
  return 0;
}
