// replay_buffer: the durable replay buffer as ROS services (see README).
#include <ros/ros.h>

#include "coder/core/memory_tuning.h"
#include "coder/ros/replay_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "replay_buffer");
  coder::core::tuneMalloc();
  try {
    coder::bridge::ReplayServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    // Two threads: a sample is served while an insert waits for the disk.
    ros::MultiThreadedSpinner spinner(2);
    spinner.spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("replay_buffer cannot start: " << e.what());
    return 1;
  }
  return 0;
}
