// actor: acts with the newest policy on the arm and feeds the replay buffer.
#include <ros/ros.h>

#include "coder/learning/torch_runtime.h"
#include "coder/ros/actor_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "actor");
  coder::learning::TorchRuntime::configure(1);
  ros::AsyncSpinner spinner(2);  // images and policies arrive while the loop waits
  spinner.start();
  try {
    coder::bridge::ActorServer actor(ros::NodeHandle(), ros::NodeHandle("~"));
    actor.run();
  } catch (const std::exception& e) {
    if (!ros::ok()) {
      return 0;  // shutting down
    }
    ROS_FATAL_STREAM("actor stopped: " << e.what());
    return 1;
  }
  return 0;
}
