#include "coder/ros/sim_arm_server.h"

#include <ros/package.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "coder/core/error.h"
#include "coder/ros/conversions.h"

namespace coder {
namespace bridge {

namespace {

visualization_msgs::Marker boxMarker(const sim::SimConfig& c, const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = "link_base";
  m.ns = "workspace";
  m.type = visualization_msgs::Marker::LINE_LIST;
  m.pose.orientation.w = 1.0;
  m.scale.x = 0.004;  // [m] line width
  m.color.r = 0.2F;
  m.color.g = 0.6F;
  m.color.b = 1.0F;
  m.color.a = 1.0F;
  const auto& lo = c.box_min;
  const auto& hi = c.box_max;
  auto corner = [&](int i) {
    geometry_msgs::Point p;
    p.x = (i & 1) ? hi[0] : lo[0];
    p.y = (i & 2) ? hi[1] : lo[1];
    p.z = (i & 4) ? hi[2] : lo[2];
    return p;
  };
  // The 12 edges join corners that differ in exactly one coordinate.
  for (int a = 0; a < 8; ++a) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if ((a & bit) == 0) {
        m.points.push_back(corner(a));
        m.points.push_back(corner(a | bit));
      }
    }
  }
  return m;
}

}  // namespace

SimArmServer::SimArmServer(ros::NodeHandle nh, ros::NodeHandle private_nh) {
  private_nh.param<std::string>("package_root", package_root_, ros::package::getPath("coder"));
  private_nh.param<std::string>("task", task_, "pickup");
  int seed = 0;
  private_nh.param("seed", seed, 0);
  next_seed_ = seed;
  sim_ = sim::XarmSim::fromPackage(package_root_, task_);
  sim_->reset(static_cast<std::uint64_t>(next_seed_++));
  state_pub_ = nh.advertise<coder::ArmState>("xarm/state", 1, true);
  joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 1);
  success_pub_ = nh.advertise<std_msgs::Bool>("xarm/success", 1, true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("xarm/markers", 1, true);
  shoulder_pub_ = nh.advertise<sensor_msgs::Image>("camera_shoulder/image_raw", 1);
  shoulder_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera_shoulder/camera_info", 1);
  gripper_pub_ = nh.advertise<sensor_msgs::Image>("camera_gripper/image_raw", 1);
  gripper_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera_gripper/camera_info", 1);
  reset_srv_ = nh.advertiseService("xarm/reset", &SimArmServer::reset, this);
  stop_srv_ = nh.advertiseService("xarm/stop", &SimArmServer::stop, this);
  clear_srv_ = nh.advertiseService("xarm/clear_error", &SimArmServer::clearError, this);
  expert_srv_ = nh.advertiseService("xarm/expert", &SimArmServer::expert, this);
  // Last: clients wait for xarm/step, and then every other service is there.
  step_srv_ = nh.advertiseService("xarm/step", &SimArmServer::step, this);
  publishAll(false);
  ROS_INFO_STREAM("xarm_sim: task " << task_ << ", seed " << seed << ", "
                                    << sim_->config().image_size << " px cameras");
}

sensor_msgs::Image SimArmServer::image(const std::vector<std::uint8_t>& obs, int camera,
                                       const ros::Time& stamp, const std::string& frame) const {
  const int side = sim_->config().image_size;
  const std::size_t plane = static_cast<std::size_t>(side) * side;
  sensor_msgs::Image img;
  img.header.stamp = stamp;
  img.header.frame_id = frame;
  img.height = img.width = static_cast<std::uint32_t>(side);
  img.encoding = "rgb8";
  img.step = static_cast<std::uint32_t>(3 * side);
  img.data.resize(3 * plane);
  for (std::size_t i = 0; i < plane; ++i) {
    for (int c = 0; c < 3; ++c) {
      img.data[3 * i + c] = obs[(3 * camera + c) * plane + i];
    }
  }
  return img;
}

coder::ArmState SimArmServer::publishAll(bool success) {
  const ros::Time stamp = ros::Time::now();
  const sim::ArmReadout arm = sim_->arm();
  coder::ArmState state;
  state.header.stamp = stamp;
  state.header.frame_id = "link_base";
  state.ee_position.x = arm.tcp[0];
  state.ee_position.y = arm.tcp[1];
  state.ee_position.z = arm.tcp[2];
  state.gripper_aperture = static_cast<float>(arm.aperture);
  state.stopped = stopped_;
  state_pub_.publish(state);

  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = sim::XarmSim::jointNames();
  joints.position = sim_->jointPositions();
  joints_pub_.publish(joints);

  std_msgs::Bool ok;
  ok.data = success;
  success_pub_.publish(ok);
  visualization_msgs::MarkerArray markers;
  markers.markers.push_back(boxMarker(sim_->config(), stamp));
  visualization_msgs::Marker goal;
  goal.header = markers.markers[0].header;
  goal.ns = "task_target";
  goal.type = visualization_msgs::Marker::SPHERE;
  const auto g = sim_->goal();
  goal.pose.position.x = g[0];
  goal.pose.position.y = g[1];
  goal.pose.position.z = g[2];
  goal.pose.orientation.w = 1.0;
  goal.scale.x = goal.scale.y = goal.scale.z = 0.03;
  goal.color.r = success ? 0.2F : 1.0F;
  goal.color.g = success ? 1.0F : 0.5F;
  goal.color.b = 0.1F;
  goal.color.a = 0.8F;
  markers.markers.push_back(goal);
  markers_pub_.publish(markers);

  const auto& obs = sim_->observation();
  const auto shoulder = image(obs, 0, stamp, "camera_shoulder_optical_frame");
  const auto gripper = image(obs, 1, stamp, "camera_gripper_optical_frame");
  shoulder_info_pub_.publish(
      cameraInfo(sim_->config().image_size, sim_->config().shoulder_fovy, shoulder.header));
  gripper_info_pub_.publish(
      cameraInfo(sim_->config().image_size, sim_->config().gripper_fovy, gripper.header));
  shoulder_pub_.publish(shoulder);
  gripper_pub_.publish(gripper);
  return state;
}

bool SimArmServer::step(coder::Step::Request& req, coder::Step::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (repeats_.answerRepeat(req, &res)) {
    return true;
  }
  if (stopped_) {
    res.ok = false;
    res.message = "arm is stopped: call xarm/clear_error first";
    res.state.stopped = true;
    return true;
  }
  try {
    const sim::SimStep s = sim_->step(fromMsg(req.action));
    res.ok = true;
    res.reward = s.reward;
    res.success = s.success;
    res.state = publishAll(s.success);
  } catch (const Error& e) {
    res.ok = false;
    res.message = e.what();
    ROS_WARN_STREAM("xarm/step refused: " << e.what());
  }
  repeats_.remember(req, res);
  return true;
}

bool SimArmServer::reset(coder::Reset::Request& req, coder::Reset::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    if (!req.task.empty() && req.task != task_) {
      auto replacement = sim::XarmSim::fromPackage(package_root_, req.task);
      sim_ = std::move(replacement);
      task_ = req.task;
    }
    const std::int64_t seed = req.seed >= 0 ? req.seed : next_seed_;
    next_seed_ = seed + 1;
    sim_->reset(static_cast<std::uint64_t>(seed));
    res.ok = true;
    res.state = publishAll(false);
  } catch (const Error& e) {
    res.ok = false;
    res.message = e.what();
    ROS_WARN_STREAM("xarm/reset refused: " << e.what());
  }
  return true;
}

bool SimArmServer::stop(coder::Stop::Request&, coder::Stop::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
  res.ok = true;
  res.message = "stopped; xarm/clear_error resumes";
  publishAll(false);
  return true;
}

bool SimArmServer::clearError(coder::ClearError::Request&, coder::ClearError::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = false;
  res.ok = true;
  res.state = publishAll(false);
  return true;
}

bool SimArmServer::expert(coder::Expert::Request&, coder::Expert::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.action = toMsg(sim_->expertAction());
  res.ok = true;
  return true;
}

}  // namespace bridge
}  // namespace coder
