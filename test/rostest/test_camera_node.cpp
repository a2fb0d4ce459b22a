// The camera node on a video file: before the file exists it keeps retrying,
// then publishes cropped, resized rgb8 images with camera_info; when the file
// disappears it says so and picks it up again when it is back.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

#include "rostest_util.h"

namespace {

using coder::rostest_util::waitFor;

void writeVideo(const std::string& video) {
  // Written under another name and renamed, so that the node never opens half a file.
  const std::string tmp = video + ".part.avi";
  cv::VideoWriter w(tmp, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(320, 240));
  ASSERT_TRUE(w.isOpened());
  for (int i = 0; i < 10; ++i) {
    cv::Mat f(240, 320, CV_8UC3, cv::Scalar(255, 0, 0));       // blue (BGR)
    f(cv::Rect(0, 0, 160, 240)).setTo(cv::Scalar(0, 200, 0));  // left half green
    w.write(f);
  }
  w.release();
  ASSERT_EQ(std::rename(tmp.c_str(), video.c_str()), 0) << video;
}

class Frames {
 public:
  explicit Frames(ros::NodeHandle& nh)
      : image_(nh.subscribe("camera_test/image_raw", 5, &Frames::onImage, this)),
        info_(nh.subscribe("camera_test/camera_info", 5, &Frames::onInfo, this)) {}
  bool connected() const { return image_.getNumPublishers() > 0; }
  int images() {
    std::lock_guard<std::mutex> lock(mutex_);
    return images_;
  }
  sensor_msgs::Image last() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }
  sensor_msgs::CameraInfo info() {
    std::lock_guard<std::mutex> lock(mutex_);
    return info_msg_;
  }
  ros::WallTime lastArrival() {
    std::lock_guard<std::mutex> lock(mutex_);
    return arrival_;
  }

 private:
  void onImage(const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = *m;
    ++images_;
    arrival_ = ros::WallTime::now();
  }
  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    info_msg_ = *m;
  }
  std::mutex mutex_;
  int images_ = 0;
  sensor_msgs::Image last_;
  sensor_msgs::CameraInfo info_msg_;
  ros::WallTime arrival_;
  ros::Subscriber image_, info_;
};

TEST(CameraNode, PublishesCroppedImagesAndSurvivesALostDevice) {
  ros::NodeHandle nh;
  std::string video;  // the camera node's device, from the launch file
  ASSERT_TRUE(ros::param::get("~video", video)) << "the test needs ~video";
  Frames frames(nh);
  ASSERT_TRUE(waitFor([&] { return frames.connected(); }, 20.0))
      << "the camera node did not come up";
  // Without its device the node stays up, publishing nothing.
  waitFor([] { return false; }, 0.5);
  EXPECT_EQ(frames.images(), 0);
  writeVideo(video);
  ASSERT_TRUE(waitFor([&] { return frames.images() >= 3; }, 20.0))
      << "no images from the camera node";
  const sensor_msgs::Image img = frames.last();
  EXPECT_EQ(img.encoding, "rgb8");
  EXPECT_EQ(img.width, 100U);
  EXPECT_EQ(img.height, 100U);
  EXPECT_EQ(img.step, 300U);
  EXPECT_EQ(img.header.frame_id, "camera_test_optical_frame");
  ASSERT_EQ(img.data.size(), 100U * 100U * 3U);
  // The crop keeps the green left half only: the right edge is green too.
  const std::uint8_t* px = &img.data[3 * (50 * 100 + 95)];
  EXPECT_GT(px[1], 150);
  EXPECT_LT(px[2], 60);
  EXPECT_EQ(frames.info().width, 100U);

  std::remove(video.c_str());
  ASSERT_TRUE(
      waitFor([&] { return (ros::WallTime::now() - frames.lastArrival()).toSec() > 0.5; }, 20.0))
      << "images kept coming after the file was removed";
  const int before = frames.images();
  writeVideo(video);
  ASSERT_TRUE(waitFor([&] { return frames.images() > before + 3; }, 20.0))
      << "the node did not reopen the file";
  std::remove(video.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_camera_node");
}
