// The xarm_sim node: a step moves the end effector as commanded and both
// images arrive stamped after it; the same seed gives the same first images;
// bad input is refused with a clear message and the node stays up.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <coder/ClearError.h>
#include <coder/Expert.h>
#include <coder/Reset.h>
#include <coder/Step.h>
#include <coder/Stop.h>

#include <limits>
#include <mutex>

#include "rostest_util.h"

namespace {

using coder::rostest_util::step;

class Images {
 public:
  explicit Images(ros::NodeHandle& nh)
      : shoulder_(nh.subscribe("camera_shoulder/image_raw", 5, &Images::onShoulder, this)),
        gripper_(nh.subscribe("camera_gripper/image_raw", 5, &Images::onGripper, this)) {}

  // Waits until both subscriptions are connected to the node's publishers.
  bool waitConnected() {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20);
    while (ros::WallTime::now() < deadline) {
      if (shoulder_.getNumPublishers() > 0 && gripper_.getNumPublishers() > 0) {
        return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  // Waits for both images stamped at or after `stamp`.
  bool waitFor(const ros::Time& stamp, sensor_msgs::Image* shoulder, sensor_msgs::Image* gripper) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10);
    while (ros::WallTime::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (last_shoulder_.header.stamp >= stamp && last_gripper_.header.stamp >= stamp &&
            !last_shoulder_.data.empty() && !last_gripper_.data.empty()) {
          *shoulder = last_shoulder_;
          *gripper = last_gripper_;
          return true;
        }
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

 private:
  void onShoulder(const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_shoulder_ = *m;
  }
  void onGripper(const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_gripper_ = *m;
  }
  std::mutex mutex_;
  sensor_msgs::Image last_shoulder_, last_gripper_;
  ros::Subscriber shoulder_, gripper_;
};

coder::Reset::Response reset(const std::string& task, std::int64_t seed) {
  coder::Reset srv;
  srv.request.task = task;
  srv.request.seed = seed;
  EXPECT_TRUE(ros::service::call("xarm/reset", srv));
  return srv.response;
}

TEST(XarmSimNode, StepMovesTheArmAndImagesFollowTheStep) {
  ros::NodeHandle nh;
  Images images(nh);
  ASSERT_TRUE(ros::service::waitForService("xarm/step", ros::Duration(30)));
  ASSERT_TRUE(images.waitConnected());
  const auto r = reset("", 3);
  ASSERT_TRUE(r.ok) << r.message;
  sensor_msgs::Image shoulder0, gripper0;
  const auto s0 = step(0, 0, 0, 1);
  ASSERT_TRUE(images.waitFor(s0.state.header.stamp, &shoulder0, &gripper0));
  EXPECT_EQ(shoulder0.encoding, "rgb8");
  EXPECT_EQ(shoulder0.width, 100U);
  EXPECT_EQ(gripper0.header.frame_id, "camera_gripper_optical_frame");

  const auto s1 = step(1, 0, 0, 1);
  ASSERT_TRUE(s1.ok) << s1.message;
  const auto s2 = step(0, 0, 0, 1);
  EXPECT_NEAR(s2.state.ee_position.x - s0.state.ee_position.x, 0.05, 0.01);
  EXPECT_NEAR(s2.state.ee_position.y, s0.state.ee_position.y, 0.01);
  sensor_msgs::Image shoulder1, gripper1;
  ASSERT_TRUE(images.waitFor(s2.state.header.stamp, &shoulder1, &gripper1));
  EXPECT_GE(shoulder1.header.stamp, s2.state.header.stamp);
  EXPECT_NE(shoulder1.data, shoulder0.data);
  EXPECT_NE(gripper1.data, gripper0.data);
}

TEST(XarmSimNode, RepeatedStepSequenceIsAnsweredWithoutSteppingAgain) {
  ASSERT_TRUE(ros::service::waitForService("xarm/step", ros::Duration(30)));
  ASSERT_TRUE(reset("", 5).ok);
  const auto first = step(1, 0, 0, 1, 901);
  ASSERT_TRUE(first.ok) << first.message;
  const auto repeat = step(1, 0, 0, 1, 901);  // a client retrying a lost reply
  EXPECT_TRUE(repeat.ok);
  EXPECT_EQ(repeat.state.header.stamp, first.state.header.stamp);
  EXPECT_DOUBLE_EQ(repeat.state.ee_position.x, first.state.ee_position.x);
  const auto next = step(1, 0, 0, 1, 902);
  EXPECT_NEAR(next.state.ee_position.x - first.state.ee_position.x, 0.05, 0.01);
}

TEST(XarmSimNode, SameSeedGivesIdenticalImages) {
  ros::NodeHandle nh;
  Images images(nh);
  ASSERT_TRUE(ros::service::waitForService("xarm/reset", ros::Duration(30)));
  ASSERT_TRUE(images.waitConnected());
  std::vector<sensor_msgs::Image> firsts;
  for (int run = 0; run < 2; ++run) {
    reset("", 11);
    const auto s = step(0, 0, 0, 1);
    sensor_msgs::Image shoulder, gripper;
    ASSERT_TRUE(images.waitFor(s.state.header.stamp, &shoulder, &gripper));
    firsts.push_back(shoulder);
    firsts.push_back(gripper);
  }
  EXPECT_EQ(firsts[0].data, firsts[2].data);
  EXPECT_EQ(firsts[1].data, firsts[3].data);
}

TEST(XarmSimNode, BadInputIsRefusedAndTheNodeStaysUp) {
  ASSERT_TRUE(ros::service::waitForService("xarm/step", ros::Duration(30)));
  const auto nan = step(std::numeric_limits<float>::quiet_NaN(), 0, 0, 0);
  EXPECT_FALSE(nan.ok);
  EXPECT_NE(nan.message.find("action.dx: value is NaN"), std::string::npos) << nan.message;
  const auto big = step(0, 0, 2.0F, 0);
  EXPECT_FALSE(big.ok);
  EXPECT_NE(big.message.find("action.dz"), std::string::npos) << big.message;
  const auto unknown = reset("juggle", 0);
  EXPECT_FALSE(unknown.ok);
  EXPECT_NE(unknown.message.find("valid tasks: reach, pickup, move, pull, switch, drawer"),
            std::string::npos)
      << unknown.message;
  // Stop refuses steps until clear_error.
  coder::Stop stop;
  ASSERT_TRUE(ros::service::call("xarm/stop", stop));
  EXPECT_FALSE(step(0, 0, 0, 0).ok);
  coder::ClearError clear;
  ASSERT_TRUE(ros::service::call("xarm/clear_error", clear));
  EXPECT_TRUE(step(0, 0, 0, 0).ok);
  coder::Expert expert;
  ASSERT_TRUE(ros::service::call("xarm/expert", expert));
  EXPECT_TRUE(expert.response.ok);
  // Switching task works and the node still answers.
  EXPECT_TRUE(reset("reach", 1).ok);
  EXPECT_TRUE(step(0, 0, -1, 0).ok);
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_xarm_sim_node");
}
