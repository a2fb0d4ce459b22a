// The xarm_driver node against a fake controller: a step moves the arm by the
// clamped amount, a target outside the box is clamped, a dropped connection
// stops motion and shows in xarm/state within 200 ms, a controller error
// surfaces and clear_error recovers, a malformed frame is survived, bad
// actions are refused; the node stays up throughout.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/ArmState.h>
#include <coder/ClearError.h>
#include <coder/Reset.h>
#include <coder/Step.h>
#include <coder/Stop.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>

#include "coder/xarm/client.h"
#include "coder/xarm/commands.h"
#include "coder/xarm/fake_controller.h"
#include "rostest_util.h"

namespace {

using coder::rostest_util::step;

using coder::xarm::ArmStateCode;
using coder::xarm::FakeController;

std::unique_ptr<FakeController> fake;

bool eventually(const std::function<bool()>& condition, double timeout_s = 10.0) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::WallTime::now() < deadline) {
    if (condition()) {
      return true;
    }
    ros::WallDuration(0.002).sleep();
  }
  return condition();
}

class States {
 public:
  explicit States(ros::NodeHandle& nh) : sub_(nh.subscribe("xarm/state", 10, &States::on, this)) {}
  coder::ArmState last() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }
  ros::WallTime lastArrival() {
    std::lock_guard<std::mutex> lock(mutex_);
    return arrival_;
  }

 private:
  void on(const coder::ArmState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = *m;
    arrival_ = ros::WallTime::now();
  }
  std::mutex mutex_;
  coder::ArmState last_;
  ros::WallTime arrival_;
  ros::Subscriber sub_;
};

coder::ClearError::Response clearError() {
  coder::ClearError srv;
  EXPECT_TRUE(ros::service::call("xarm/clear_error", srv));
  return srv.response;
}

class XarmDriverNode : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("xarm/step", ros::Duration(30)));
    ASSERT_TRUE(ros::service::waitForService("xarm/reset", ros::Duration(30)));
    coder::Reset reset;
    ASSERT_TRUE(ros::service::call("xarm/reset", reset));
    if (!reset.response.ok) {  // a previous test left the arm stopped
      ASSERT_TRUE(clearError().ok);
      ASSERT_TRUE(ros::service::call("xarm/reset", reset));
    }
    ASSERT_TRUE(reset.response.ok) << reset.response.message;
  }
};

TEST_F(XarmDriverNode, StepMovesTheArmByTheScaledAction) {
  const auto before = fake->pose();
  const auto res = step(1.0F, 0.0F, -0.4F, 1.0F);
  ASSERT_TRUE(res.ok) << res.message;
  const auto after = fake->pose();
  EXPECT_NEAR(after.position_mm[0] - before.position_mm[0], 50.0F, 0.5F);
  EXPECT_NEAR(after.position_mm[2] - before.position_mm[2], -20.0F, 0.5F);
  EXPECT_NEAR(res.state.ee_position.x, after.position_mm[0] / 1000.0, 1e-3);
  EXPECT_EQ(res.state.header.frame_id, "link_base");
}

TEST_F(XarmDriverNode, RepeatedStepSequenceIsAnsweredWithoutMovingAgain) {
  const auto first = step(1.0F, 0.0F, 0.0F, 0.0F, 77);
  ASSERT_TRUE(first.ok) << first.message;
  const auto moves = fake->moveCommands();
  const auto pose = fake->pose();
  const auto repeat = step(1.0F, 0.0F, 0.0F, 0.0F, 77);  // a client retrying a lost reply
  EXPECT_TRUE(repeat.ok);
  EXPECT_EQ(fake->moveCommands(), moves);
  EXPECT_NEAR(fake->pose().position_mm[0], pose.position_mm[0], 0.5F);
  EXPECT_EQ(repeat.state.header.stamp, first.state.header.stamp);
  ASSERT_TRUE(step(1.0F, 0.0F, 0.0F, 0.0F, 78).ok);  // the next sequence moves
  EXPECT_GT(fake->moveCommands(), moves);
}

TEST_F(XarmDriverNode, TargetOutsideTheBoxIsClamped) {
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(step(0.0F, -1.0F, 0.0F, 0.0F).ok);
  }
  EXPECT_NEAR(fake->pose().position_mm[1], -200.0F, 0.5F);  // box_min.y of config/xarm.yaml
  EXPECT_EQ(fake->errorCode(), 0);
}

TEST_F(XarmDriverNode, BadActionsAreRefusedAndTheNodeStaysUp) {
  const auto moves = fake->moveCommands();
  auto res = step(std::numeric_limits<float>::quiet_NaN(), 0, 0, 0);
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.message.find("dx"), std::string::npos) << res.message;
  res = step(0, 0, 2.0F, 0);
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.message.find("dz"), std::string::npos) << res.message;
  EXPECT_EQ(fake->moveCommands(), moves);
  EXPECT_TRUE(step(0.1F, 0, 0, 0).ok);
}

TEST_F(XarmDriverNode, ControllerErrorSurfacesInStateAndClearErrorRecovers) {
  ros::NodeHandle nh;
  States states(nh);
  fake->injectError(31);
  ASSERT_TRUE(eventually([&] { return states.last().error_code == 31; }));
  EXPECT_EQ(states.last().error_text, "collision");
  EXPECT_TRUE(states.last().stopped);
  EXPECT_FALSE(step(0.1F, 0, 0, 0).ok);
  const auto cleared = clearError();
  ASSERT_TRUE(cleared.ok) << cleared.message;
  EXPECT_EQ(cleared.state.error_code, 0);
  EXPECT_EQ(fake->errorCode(), 0);
  EXPECT_TRUE(step(0.1F, 0, 0, 0).ok);
}

TEST_F(XarmDriverNode, DroppedConnectionStopsMotionAndIsReportedWithin200ms) {
  ros::NodeHandle nh;
  States states(nh);
  ASSERT_TRUE(eventually([&] { return !states.lastArrival().isZero(); }));
  // A slow move in flight, commanded past the driver as a runaway would be.
  coder::xarm::ClientOptions o;
  o.host = "127.0.0.1";
  o.port = fake->commandPort();
  coder::xarm::Client direct(o);
  auto far = fake->pose();
  far.position_mm[0] = 560.0F;
  ASSERT_TRUE(fake->state() == ArmStateCode::kReady);
  const ros::WallTime dropped = ros::WallTime::now();
  direct.call(coder::xarm::Commands::moveLine(far, 20.0F, 1000.0F));
  direct.disconnect();
  fake->dropConnections(std::chrono::milliseconds(300));
  ASSERT_TRUE(eventually(
      [&] { return states.last().error_text.find("connection lost") != std::string::npos; }));
  const double reported_after = (states.lastArrival() - dropped).toSec();
  std::cout << "connection loss reported on xarm/state after " << 1000.0 * reported_after
            << " ms\n";
  EXPECT_LT(reported_after, 0.2);
  EXPECT_TRUE(states.last().stopped);
  ASSERT_TRUE(eventually([&] { return fake->state() == ArmStateCode::kStopped; }));
  EXPECT_LT(fake->pose().position_mm[0], 500.0F);
  ASSERT_TRUE(eventually([&] { return clearError().ok; }));
  EXPECT_TRUE(step(0.0F, 0.0F, 0.1F, 0.0F).ok);
}

TEST_F(XarmDriverNode, MalformedFrameIsLoggedAndSurvived) {
  fake->sendMalformedReply();
  const auto bad = step(0.1F, 0, 0, 0);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("protocol id"), std::string::npos) << bad.message;
  fake->sendMalformedReport();
  const auto good = step(0.1F, 0, 0, 0);
  EXPECT_TRUE(good.ok) << good.message;
}

TEST_F(XarmDriverNode, EmergencyStopIsConfirmed) {
  coder::Stop stop;
  ASSERT_TRUE(ros::service::call("xarm/stop", stop));
  EXPECT_TRUE(stop.response.ok) << stop.response.message;
  EXPECT_EQ(fake->state(), ArmStateCode::kStopped);
  EXPECT_FALSE(step(0.1F, 0, 0, 0).ok);
  EXPECT_TRUE(clearError().ok);
}

// Starts the driver node against the fake's ports, which the kernel chose
// (a fixed port can be taken by another process's ephemeral one). The node
// binary sits next to this test's.
pid_t startDriver() {
  ros::param::set("/xarm_driver/robot_ip", std::string("127.0.0.1"));
  ros::param::set("/xarm_driver/command_port", fake->commandPort());
  ros::param::set("/xarm_driver/report_port", fake->reportPort());
  ros::param::set("/xarm_driver/speed", 0.5);
  ros::param::set("/xarm_driver/state_rate", 100.0);
  char self[4096] = {0};
  if (::readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0) {
    return -1;
  }
  std::string path = std::string(self).substr(0, std::string(self).rfind('/')) + "/xarm_driver";
  std::string name_arg = "__name:=xarm_driver";
  char* args[] = {&path[0], &name_arg[0], nullptr};
  pid_t pid = -1;
  if (::posix_spawn(&pid, path.c_str(), nullptr, nullptr, args, environ) != 0) {
    return -1;
  }
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  coder::xarm::FakeControllerOptions options;
  options.command_port = 0;
  options.report_port = 0;
  options.home.position_mm = {400.0F, 0.0F, 150.0F};
  fake = std::make_unique<FakeController>(options);
  ros::init(argc, argv, "test_xarm_driver_node");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const pid_t driver = startDriver();
  if (driver < 0) {
    std::cerr << "cannot start the xarm_driver node\n";
    return 1;
  }
  const int rc = RUN_ALL_TESTS();
  ::kill(driver, SIGINT);
  int status = 0;
  ::waitpid(driver, &status, 0);
  fake.reset();
  return rc;
}
