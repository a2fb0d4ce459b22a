// robot_state_publisher, fed joint_states, must publish the gripper TCP where
// the vendor's xArm 6 kinematics put it.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "rostest_util.h"

namespace {

// Vendor joint table: origin xyz and roll; each joint turns about its z axis.
struct JointOrigin {
  double x, y, z, roll;
};
constexpr double kHalfPi = M_PI / 2.0;
const std::array<JointOrigin, 6> kJoints = {{{0, 0, 0.267, 0},
                                             {0, 0, 0, -kHalfPi},
                                             {0.0535, -0.2845, 0, 0},
                                             {0.0775, 0.3425, 0, -kHalfPi},
                                             {0, 0, 0, kHalfPi},
                                             {0.076, 0.097, 0, -kHalfPi}}};
constexpr double kTcpOffset = 0.172;  // [m] along the gripper z axis

Eigen::Vector3d tcpPosition(const std::array<double, 6>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < 6; ++i) {
    t.translate(Eigen::Vector3d(kJoints[i].x, kJoints[i].y, kJoints[i].z));
    t.rotate(Eigen::AngleAxisd(kJoints[i].roll, Eigen::Vector3d::UnitX()));
    t.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
  }
  return t * Eigen::Vector3d(0, 0, kTcpOffset);
}

TEST(RobotDescription, TfMatchesVendorKinematics) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);

  const std::array<std::array<double, 6>, 3> configs = {
      {{0, 0, 0, 0, 0, 0}, {0.3, -0.4, -0.8, 0.2, 1.2, -0.5}, {-1.0, 0.5, -1.5, 0, 1.0, 0.7}}};
  for (std::size_t c = 0; c < configs.size(); ++c) {
    sensor_msgs::JointState js;
    js.name = {"joint1", "joint2", "joint3", "joint4", "joint5", "joint6", "left_finger_joint"};
    js.position.assign(configs[c].begin(), configs[c].end());
    js.position.push_back(0.02);
    geometry_msgs::TransformStamped tf;
    bool found = false;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while (!found && ros::WallTime::now() < deadline) {
      js.header.stamp = ros::Time::now();
      pub.publish(js);
      ros::WallDuration(0.05).sleep();
      try {
        tf = buffer.lookupTransform("link_base", "link_tcp", js.header.stamp, ros::Duration(0.5));
        found = true;
      } catch (const tf2::TransformException&) {
      }
    }
    ASSERT_TRUE(found) << "no tf link_base -> link_tcp for configuration " << c;
    const Eigen::Vector3d expected = tcpPosition(configs[c]);
    EXPECT_NEAR(tf.transform.translation.x, expected.x(), 1e-4) << "configuration " << c;
    EXPECT_NEAR(tf.transform.translation.y, expected.y(), 1e-4) << "configuration " << c;
    EXPECT_NEAR(tf.transform.translation.z, expected.z(), 1e-4) << "configuration " << c;
  }
  // Both camera optical frames exist for the image pipeline.
  EXPECT_TRUE(buffer.canTransform("world", "camera_shoulder_optical_frame", ros::Time(0),
                                  ros::Duration(5.0)));
  EXPECT_TRUE(buffer.canTransform("link_tcp", "camera_gripper_optical_frame", ros::Time(0),
                                  ros::Duration(5.0)));
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_robot_description");
}
