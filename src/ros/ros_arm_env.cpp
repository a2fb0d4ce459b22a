#include "coder/ros/ros_arm_env.h"

#include <chrono>
#include <random>

#include "coder/core/error.h"
#include "coder/ros/conversions.h"

namespace coder {
namespace bridge {

RosArmEnv::RosArmEnv(ros::NodeHandle nh, std::string task, int episode_length, int image_size,
                     double image_timeout)
    : nh_(nh),
      task_(std::move(task)),
      episode_length_(episode_length),
      image_size_(image_size),
      image_timeout_(image_timeout),
      step_sequence_(std::random_device{}() |
                     (static_cast<std::uint64_t>(std::random_device{}()) << 32)) {
  shoulder_sub_ = nh_.subscribe<sensor_msgs::Image>(
      "camera_shoulder/image_raw", 2,
      [this](const sensor_msgs::Image::ConstPtr& m) { onImage(0, m); });
  gripper_sub_ = nh_.subscribe<sensor_msgs::Image>(
      "camera_gripper/image_raw", 2,
      [this](const sensor_msgs::Image::ConstPtr& m) { onImage(1, m); });
  obs_.assign(static_cast<std::size_t>(6) * image_size_ * image_size_, 0);
}

void RosArmEnv::onImage(int camera, const sensor_msgs::Image::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_[camera] = msg;
  }
  images_changed_.notify_all();
}

void RosArmEnv::useTeleop(bool reward, bool demos, bool interventions) {
  teleop_reward_ = reward;
  teleop_demos_ = demos;
  teleop_interventions_ = interventions;
  if ((reward || demos || interventions) && !teleop_sub_) {
    teleop_sub_ = nh_.subscribe("teleop/command", 20, &RosArmEnv::onTeleop, this);
  }
}

void RosArmEnv::onTeleop(const coder::TeleopCommand::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg->success) {
      success_pressed_ = true;
    }
    if (msg->start) {
      ++start_presses_;
    }
    if (msg->deadman) {
      teleop_ = msg;
      ++teleop_count_;
    }
  }
  images_changed_.notify_all();
}

void RosArmEnv::waitForImages(const ros::Time& after) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto fresh = [&] {
    return latest_[0] && latest_[1] && latest_[0]->header.stamp >= after &&
           latest_[1]->header.stamp >= after;
  };
  if (!images_changed_.wait_for(lock, std::chrono::duration<double>(image_timeout_), fresh)) {
    throw Error("no camera images stamped after the step within " + std::to_string(image_timeout_) +
                " s on camera_shoulder/image_raw and camera_gripper/image_raw");
  }
  const std::size_t plane = static_cast<std::size_t>(image_size_) * image_size_;
  for (int cam = 0; cam < 2; ++cam) {
    const sensor_msgs::Image& img = *latest_[cam];
    if (img.encoding != "rgb8" || img.width != static_cast<std::uint32_t>(image_size_) ||
        img.height != static_cast<std::uint32_t>(image_size_) || img.data.size() < 3 * plane) {
      throw InvalidInput("camera image: expected rgb8 " + std::to_string(image_size_) + "x" +
                         std::to_string(image_size_) + ", got " + img.encoding + " " +
                         std::to_string(img.width) + "x" + std::to_string(img.height));
    }
    for (std::size_t i = 0; i < plane; ++i) {
      for (int c = 0; c < 3; ++c) {
        obs_[(3 * cam + c) * plane + i] =
            img.data[img.step * (i / image_size_) + 3 * (i % image_size_) + c];
      }
    }
  }
}

void RosArmEnv::waitForOperator(std::unique_lock<std::mutex>* lock,
                                const std::function<bool()>& ready,
                                const std::function<std::string()>& hint, double hint_every_s,
                                const std::string& what) {
  ros::WallTime next_hint = ros::WallTime::now();
  while (!ready()) {
    if (!ros::ok()) {
      throw Error("shutting down while waiting for " + what);
    }
    if (ros::WallTime::now() >= next_hint) {
      ROS_INFO_STREAM(hint());
      next_hint = ros::WallTime::now() + ros::WallDuration(hint_every_s);
    }
    images_changed_.wait_for(*lock, std::chrono::milliseconds(100));
  }
}

void RosArmEnv::reset(std::uint64_t seed) {
  // Images published before our subscriptions connect are lost: wait for them.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(image_timeout_);
  while (shoulder_sub_.getNumPublishers() == 0 || gripper_sub_.getNumPublishers() == 0) {
    if (!ros::ok() || ros::WallTime::now() > deadline) {
      throw Error("no publisher on camera_shoulder/image_raw and camera_gripper/image_raw");
    }
    ros::WallDuration(0.02).sleep();
  }
  coder::Reset srv;
  srv.request.task = task_;
  srv.request.seed = static_cast<std::int64_t>(seed);
  reset_link_.call(&srv);
  if (!srv.response.ok) {
    throw Error("xarm/reset refused: " + srv.response.message);
  }
  steps_ = 0;
  if (teleop_reward_) {
    // A person resets the real scene: the episode starts on their Start press.
    // A press since the previous episode ended counts, also one given while
    // the arm was still moving home.
    std::unique_lock<std::mutex> lock(mutex_);
    waitForOperator(
        &lock, [this] { return start_presses_ != start_used_; },
        [] { return std::string("actor: the arm is home; set up the scene, then press Start"); },
        30.0, "the Start button");
    start_used_ = start_presses_;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    success_pressed_ = false;
    teleop_used_ = teleop_count_;  // commands given before the episode do not count
  }
  waitForImages(srv.response.state.header.stamp);
}

core::StepResult RosArmEnv::step(const core::Action& action) {
  action.validate();
  coder::Step srv;
  srv.request.action = toMsg(action);
  if (++step_sequence_ == 0) {
    ++step_sequence_;  // 0 means "no sequence"
  }
  srv.request.sequence = step_sequence_;
  step_link_.call(&srv);
  if (!srv.response.ok) {
    throw Error("xarm/step refused: " + srv.response.message);
  }
  ++steps_;
  waitForImages(srv.response.state.header.stamp);
  core::StepResult r;
  r.reward = srv.response.reward;
  r.success = srv.response.success;
  if (teleop_reward_) {
    std::lock_guard<std::mutex> lock(mutex_);
    r.success = success_pressed_;
    r.reward = success_pressed_ ? 1.0F : 0.0F;
  }
  r.done = steps_ >= episode_length_;
  if (r.done) {
    std::lock_guard<std::mutex> lock(mutex_);
    start_used_ = start_presses_;  // the next episode needs a press after this one
  }
  return r;
}

bool RosArmEnv::hasExpert() const {
  return teleop_demos_ || ros::service::exists("xarm/expert", false);
}

bool RosArmEnv::intervene(core::Action* action) {
  if (!teleop_interventions_) {
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // A command counts while it is fresh: the teleop node repeats it at its
  // rate for as long as the deadman is held.
  if (!teleop_ || teleop_count_ == teleop_used_ ||
      (ros::Time::now() - teleop_->header.stamp).toSec() > 0.5) {
    return false;
  }
  teleop_used_ = teleop_count_;
  *action = fromMsg(teleop_->action);
  return true;
}

core::Action RosArmEnv::expertAction() {
  if (teleop_demos_) {
    std::unique_lock<std::mutex> lock(mutex_);
    waitForOperator(
        &lock, [this] { return teleop_count_ != teleop_used_; },
        [this] {
          return "actor: demonstration step " + std::to_string(steps_ + 1) + "/" +
                 std::to_string(episode_length_) + ": waiting for the joystick (hold the deadman)";
        },
        10.0, "the operator");
    teleop_used_ = teleop_count_;
    return fromMsg(teleop_->action);
  }
  coder::Expert srv;
  expert_link_.call(&srv);
  if (!srv.response.ok) {
    throw Error("xarm/expert refused: " + srv.response.message);
  }
  return fromMsg(srv.response.action);
}

}  // namespace bridge
}  // namespace coder
