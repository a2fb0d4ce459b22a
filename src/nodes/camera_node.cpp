// camera: one real camera (V4L2 device, video file or URL), cropped and
// resized to the policy's square rgb8 images.
#include <ros/ros.h>

#include "coder/ros/camera_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "camera");
  try {
    coder::bridge::CameraServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("camera cannot start: " << e.what());
    return 1;
  }
  return 0;
}
