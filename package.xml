<?xml version="1.0"?>
<package format="3">
  <name>coder</name>
  <version>0.1.0</version>
  <description>
    CoDER on ROS 1: a UFACTORY xArm learns manipulation skills from two RGB
    cameras in under an hour, from about ten joystick demonstrations,
    contrastive encoder pre-training and Soft Actor-Critic with random-crop
    augmentation. A MuJoCo xArm stands in for the robot.
  </description>
  <maintainer email="dev@coder.local">coder developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>

  <!-- System libraries (Debian packages, installed by scripts/install_deps.sh). -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>
  <depend>libopencv-dev</depend>
  <depend>libtorch-dev</depend>
  <depend>libmujoco-dev</depend>
  <depend>libegl-dev</depend>
  <depend>libosmesa6-dev</depend>

  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
