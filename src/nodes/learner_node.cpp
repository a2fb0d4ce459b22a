// learner: contrastive pre-training, then SAC updates; publishes policies.
#include <ros/ros.h>

#include "coder/learning/torch_runtime.h"
#include "coder/ros/learner_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "learner");
  ros::NodeHandle private_nh("~");
  int threads = 2;
  private_nh.param("threads", threads, 2);
  coder::learning::TorchRuntime::configure(threads);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  try {
    coder::bridge::LearnerServer learner(ros::NodeHandle(), private_nh);
    learner.run();
  } catch (const std::exception& e) {
    if (!ros::ok()) {
      return 0;
    }
    ROS_FATAL_STREAM("learner stopped: " << e.what());
    return 1;
  }
  return 0;
}
