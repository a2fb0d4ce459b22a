#include "coder/ros/xarm_driver_server.h"

#include <ros/package.h>
#include <sensor_msgs/JointState.h>

#include <vector>

#include "coder/core/error.h"
#include "coder/ros/conversions.h"
#include "coder/sim/xarm_sim.h"

namespace coder {
namespace bridge {

namespace {

void overrideArray(const ros::NodeHandle& nh, const std::string& name,
                   std::array<double, 3>* value) {
  std::vector<double> v;
  if (!nh.getParam(name, v)) {
    return;
  }
  if (v.size() != 3) {
    throw ConfigError("parameter " + nh.resolveName(name) +
                      ": expected 3 numbers [x, y, z] in metres, got " + std::to_string(v.size()));
  }
  std::copy(v.begin(), v.end(), value->begin());
}

}  // namespace

XarmDriverServer::XarmDriverServer(ros::NodeHandle nh, ros::NodeHandle private_nh) {
  std::string config_path;
  private_nh.param<std::string>("config", config_path,
                                ros::package::getPath("coder") + "/config/xarm.yaml");
  xarm::DriverConfig config = xarm::DriverConfig::load(config_path);
  private_nh.getParam("robot_ip", config.robot_ip);
  private_nh.getParam("command_port", config.command_port);
  private_nh.getParam("report_port", config.report_port);
  private_nh.getParam("step_size", config.step_size);
  private_nh.getParam("speed", config.speed);
  overrideArray(private_nh, "box_min", &config.box_min);
  overrideArray(private_nh, "box_max", &config.box_max);
  config.validate(config_path + " with the node's parameters");
  double rate = 50.0;
  private_nh.param("state_rate", rate, 50.0);
  if (!(rate > 0.0 && rate <= 1000.0)) {
    throw ConfigError("parameter " + private_nh.resolveName("state_rate") +
                      ": must lie in (0, 1000] Hz");
  }

  ROS_INFO_STREAM("xarm_driver: connecting to "
                  << config.robot_ip << ":" << config.command_port << " (reports on "
                  << config.report_port << "), step " << config.step_size << " m, speed "
                  << config.speed << " m/s, box [" << config.box_min[0] << ", " << config.box_min[1]
                  << ", " << config.box_min[2] << "] .. [" << config.box_max[0] << ", "
                  << config.box_max[1] << ", " << config.box_max[2] << "] m");
  driver_ = std::make_unique<xarm::ArmDriver>(
      config, [](const std::string& line) { ROS_WARN_STREAM(line); });
  driver_->connect();

  state_pub_ = nh.advertise<coder::ArmState>("xarm/state", 1, true);
  joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 1);
  reset_srv_ = nh.advertiseService("xarm/reset", &XarmDriverServer::reset, this);
  stop_srv_ = nh.advertiseService("xarm/stop", &XarmDriverServer::stop, this);
  clear_srv_ = nh.advertiseService("xarm/clear_error", &XarmDriverServer::clearError, this);
  // Last: clients wait for xarm/step, and then every other service is there.
  step_srv_ = nh.advertiseService("xarm/step", &XarmDriverServer::step, this);
  timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), &XarmDriverServer::publish, this);
  ROS_INFO_STREAM("xarm_driver: ready");
}

coder::ArmState XarmDriverServer::toMsg(const xarm::ArmStatus& s) const {
  coder::ArmState m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = "link_base";
  m.ee_position.x = s.position[0];
  m.ee_position.y = s.position[1];
  m.ee_position.z = s.position[2];
  m.gripper_aperture = static_cast<float>(s.gripper_aperture);
  m.moving = s.moving;
  m.stopped = s.stopped;
  m.error_code = s.error_code;
  m.error_text = s.error_text;
  return m;
}

void XarmDriverServer::publish(const ros::WallTimerEvent&) {
  const xarm::ArmStatus s = driver_->status();
  if (s.error_text != last_fault_) {
    if (!s.error_text.empty()) {
      ROS_ERROR_STREAM("xarm_driver: "
                       << s.error_text
                       << (s.stopped ? " (arm stopped; call xarm/clear_error)" : ""));
    }
    last_fault_ = s.error_text;
  }
  const coder::ArmState state = toMsg(s);
  state_pub_.publish(state);
  sensor_msgs::JointState joints;
  joints.header.stamp = state.header.stamp;
  joints.name = sim::XarmSim::jointNames();  // the URDF's joints, as the simulator names them
  joints.position.assign(s.joints.begin(), s.joints.begin() + 6);
  joints.position.push_back(0.5 * s.gripper_aperture);
  joints.position.push_back(0.5 * s.gripper_aperture);
  joints_pub_.publish(joints);
}

bool XarmDriverServer::step(coder::Step::Request& req, coder::Step::Response& res) {
  std::lock_guard<std::mutex> lock(step_mutex_);
  if (repeats_.answerRepeat(req, &res)) {
    ROS_WARN_STREAM("xarm/step: step " << req.sequence << " repeated; answered without moving");
    return true;
  }
  try {
    const xarm::StepOutcome out = driver_->step(fromMsg(req.action));
    res.ok = out.ok;
    res.message = out.message;
    res.state = toMsg(out.status);
    if (!out.ok) {
      ROS_WARN_STREAM("xarm/step failed: " << out.message);
    }
  } catch (const InvalidInput& e) {
    res.ok = false;
    res.message = e.what();
    res.state = toMsg(driver_->status());
    ROS_WARN_STREAM("xarm/step refused: " << e.what());
  }
  repeats_.remember(req, res);
  return true;
}

bool XarmDriverServer::reset(coder::Reset::Request& req, coder::Reset::Response& res) {
  if (!req.task.empty()) {
    ROS_DEBUG_STREAM("xarm/reset: task " << req.task << " is set up by hand on the real arm");
  }
  const xarm::StepOutcome out = driver_->moveHome();
  res.ok = out.ok;
  res.message = out.message;
  res.state = toMsg(out.status);
  return true;
}

bool XarmDriverServer::stop(coder::Stop::Request&, coder::Stop::Response& res) {
  res.ok = driver_->emergencyStop(&res.message);
  return true;
}

bool XarmDriverServer::clearError(coder::ClearError::Request&, coder::ClearError::Response& res) {
  res.ok = driver_->clearError(&res.message);
  res.state = toMsg(driver_->status());
  if (res.ok) {
    ROS_INFO_STREAM("xarm/clear_error: " << res.message);
  } else {
    ROS_WARN_STREAM("xarm/clear_error: " << res.message);
  }
  return true;
}

}  // namespace bridge
}  // namespace coder
