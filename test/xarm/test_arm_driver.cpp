#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "coder/core/error.h"
#include "coder/xarm/arm_driver.h"
#include "coder/xarm/client.h"
#include "coder/xarm/commands.h"
#include "coder/xarm/fake_controller.h"

namespace coder {
namespace xarm {
namespace {

using std::chrono::milliseconds;

// Polls `condition` until it holds or `timeout` passes.
bool eventually(const std::function<bool()>& condition, milliseconds timeout = milliseconds(3000)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) {
      return true;
    }
    std::this_thread::sleep_for(milliseconds(2));
  }
  return condition();
}

FakeControllerOptions fakeAtHome() {
  FakeControllerOptions o;
  o.home.position_mm = {400.0F, 0.0F, 150.0F};
  o.home.rpy_rad = {3.14159F, 0.0F, 0.0F};
  return o;
}

ClientOptions clientFor(const FakeController& fake) {
  ClientOptions o;
  o.host = "127.0.0.1";
  o.port = fake.commandPort();
  o.reply_timeout = milliseconds(200);
  o.connect_timeout = milliseconds(200);
  o.backoff_initial = milliseconds(10);
  o.connect_attempts = 3;
  return o;
}

DriverConfig driverFor(const FakeController& fake) {
  DriverConfig c;
  c.robot_ip = "127.0.0.1";
  c.command_port = fake.commandPort();
  c.report_port = fake.reportPort();
  c.speed = 0.5;  // [m/s] quick steps keep the test short
  c.reply_timeout = 0.2;
  c.connect_timeout = 0.2;
  c.watchdog_timeout = 0.1;
  c.motion_timeout = 2.0;
  return c;
}

TEST(Client, CallsAndMatchesRepliesByTransactionId) {
  FakeController fake(fakeAtHome());
  Client client(clientFor(fake));
  client.connect();
  EXPECT_EQ(Commands::parseState(client.call(Commands::getState())), ArmStateCode::kReady);

  fake.stallReplies(milliseconds(300));
  EXPECT_THROW(client.call(Commands::getTcpPose()), ConnectionError);
  fake.stallReplies(milliseconds(0));
  // The late pose reply arrives first and is discarded by its transaction id.
  EXPECT_EQ(Commands::parseState(client.call(Commands::getState())), ArmStateCode::kReady);
  EXPECT_EQ(client.staleReplies(), 1U);
}

TEST(Client, MalformedReplyIsAnErrorAndTheNextCallReconnects) {
  FakeController fake(fakeAtHome());
  Client client(clientFor(fake));
  fake.sendMalformedReply();
  try {
    client.call(Commands::getState());
    FAIL() << "a reply with a wrong protocol id was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("protocol id"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(client.connected());
  EXPECT_EQ(Commands::parseState(client.call(Commands::getState())), ArmStateCode::kReady);
}

TEST(Client, ConnectGivesUpAfterItsAttemptsNamingThePeer) {
  int port = 0;
  {
    Listener probe(0);  // a port that nothing listens on once closed
    port = probe.port();
  }
  ClientOptions o;
  o.host = "127.0.0.1";
  o.port = port;
  o.connect_attempts = 3;
  o.backoff_initial = milliseconds(5);
  int attempts_logged = 0;
  Client client(o, [&](const std::string&) { ++attempts_logged; });
  try {
    client.connect();
    FAIL();
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(port)), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(attempts_logged, 3);
}

class ArmDriverTest : public ::testing::Test {
 protected:
  ArmDriverTest() : fake(fakeAtHome()), driver(driverFor(fake)) {}
  FakeController fake;
  ArmDriver driver;
};

TEST_F(ArmDriverTest, ConnectPushesTheBoxAsTheControllersBoundary) {
  driver.connect();
  const Boundary b = fake.boundary();
  EXPECT_EQ(b.x_max, 580);  // 0.57 m + 1 cm margin
  EXPECT_EQ(b.x_min, 220);
  EXPECT_EQ(b.y_min, -210);
  EXPECT_EQ(b.z_min, 5);
  EXPECT_TRUE(fake.fenceOn());
  EXPECT_EQ(fake.state(), ArmStateCode::kReady);
  EXPECT_TRUE(driver.status().connected);
}

TEST_F(ArmDriverTest, StepMovesByTheScaledActionAndDrivesTheGripper) {
  driver.connect();
  const StepOutcome out = driver.step(core::Action{1.0F, -0.5F, 0.0F, -1.0F});
  ASSERT_TRUE(out.ok) << out.message;
  EXPECT_FALSE(out.clamped);
  const Pose p = fake.pose();
  EXPECT_NEAR(p.position_mm[0], 450.0F, 0.5F);
  EXPECT_NEAR(p.position_mm[1], -25.0F, 0.5F);
  EXPECT_NEAR(p.position_mm[2], 150.0F, 0.5F);
  EXPECT_NEAR(out.status.position[0], 0.45, 1e-3);
  EXPECT_EQ(fake.gripperPosition(), 0);
  EXPECT_NEAR(out.status.gripper_aperture, 0.0, 1e-6);
}

TEST_F(ArmDriverTest, TargetsOutsideTheBoxAreClampedBeforeTheyAreSent) {
  driver.connect();
  for (int i = 0; i < 4; ++i) {
    const StepOutcome out = driver.step(core::Action{0.0F, 0.0F, 1.0F, 1.0F});
    ASSERT_TRUE(out.ok) << out.message;
  }
  const StepOutcome out = driver.step(core::Action{0.0F, 0.0F, 1.0F, 1.0F});
  ASSERT_TRUE(out.ok) << out.message;
  EXPECT_TRUE(out.clamped);
  EXPECT_NEAR(out.target[2], 0.25, 1e-9);
  EXPECT_NEAR(fake.pose().position_mm[2], 250.0F, 0.5F);
  EXPECT_EQ(fake.errorCode(), 0);  // the controller's fence never had to act
}

TEST_F(ArmDriverTest, InvalidActionsAreRefusedBeforeAnythingIsSent) {
  driver.connect();
  const auto moves = fake.moveCommands();
  EXPECT_THROW(driver.step(core::Action{std::numeric_limits<float>::quiet_NaN(), 0, 0, 0}),
               InvalidInput);
  EXPECT_THROW(driver.step(core::Action{0, 1.5F, 0, 0}), InvalidInput);
  EXPECT_THROW(driver.step(core::Action{0, 0, std::numeric_limits<float>::infinity(), 0}),
               InvalidInput);
  EXPECT_EQ(fake.moveCommands(), moves);
}

TEST_F(ArmDriverTest, ControllerErrorSurfacesAndClearErrorRecovers) {
  driver.connect();
  fake.injectError(31);
  ASSERT_TRUE(eventually([&] { return driver.status().error_code == 31; }));
  EXPECT_EQ(driver.status().error_text, "collision");
  EXPECT_TRUE(driver.status().stopped);
  const StepOutcome refused = driver.step(core::Action{0.2F, 0, 0, 0});
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("clear_error"), std::string::npos) << refused.message;

  std::string message;
  ASSERT_TRUE(driver.clearError(&message)) << message;
  EXPECT_EQ(fake.errorCode(), 0);
  EXPECT_EQ(fake.state(), ArmStateCode::kReady);
  EXPECT_EQ(driver.status().error_code, 0);
  EXPECT_TRUE(driver.step(core::Action{0.2F, 0, 0, 0}).ok);
}

TEST_F(ArmDriverTest, DroppedConnectionStopsTheArmAndIsReportedQuickly) {
  driver.connect();
  // A long move in flight: 0.2 m at 20 mm/s would take 10 s.
  Client direct(clientFor(fake));
  Pose far = fake.pose();
  far.position_mm[0] = 560.0F;
  direct.call(Commands::moveLine(far, 20.0F, 1000.0F));
  direct.disconnect();
  ASSERT_TRUE(eventually([&] { return fake.state() == ArmStateCode::kMoving; }));

  const auto dropped = std::chrono::steady_clock::now();
  fake.dropConnections(milliseconds(300));
  ASSERT_TRUE(eventually([&] { return !driver.status().connected && driver.status().stopped; }));
  const auto reported = std::chrono::steady_clock::now() - dropped;
  EXPECT_LT(std::chrono::duration_cast<milliseconds>(reported).count(), 200);
  EXPECT_NE(driver.status().error_text.find("connection lost"), std::string::npos)
      << driver.status().error_text;
  // Once the controller answers again, the driver stops the motion.
  ASSERT_TRUE(eventually([&] { return fake.state() == ArmStateCode::kStopped; }));
  EXPECT_LT(fake.pose().position_mm[0], 500.0F);
  std::string message;
  ASSERT_TRUE(eventually([&] { return driver.clearError(&message); })) << message;
  const StepOutcome out = driver.step(core::Action{0, 0, -0.2F, 0});
  EXPECT_TRUE(out.ok) << out.message;
}

TEST_F(ArmDriverTest, MotionWithoutAStepIsStoppedByTheWatchdog) {
  driver.connect();
  Client direct(clientFor(fake));
  Pose far = fake.pose();
  far.position_mm[1] = 150.0F;
  direct.call(Commands::moveLine(far, 20.0F, 1000.0F));
  ASSERT_TRUE(eventually([&] { return fake.state() == ArmStateCode::kStopped; }));
  ASSERT_TRUE(eventually([&] {
    return driver.status().error_text.find("no step") != std::string::npos;
  })) << driver.status().error_text;
  EXPECT_TRUE(driver.status().stopped);
}

TEST_F(ArmDriverTest, MalformedReplyFailsOneStepAndTheDriverCarriesOn) {
  driver.connect();
  fake.sendMalformedReply();
  const StepOutcome bad = driver.step(core::Action{0.1F, 0, 0, 0});
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("protocol id"), std::string::npos) << bad.message;
  const StepOutcome good = driver.step(core::Action{0.1F, 0, 0, 0});
  EXPECT_TRUE(good.ok) << good.message;
}

TEST_F(ArmDriverTest, MalformedReportIsSurvived) {
  driver.connect();
  fake.sendMalformedReport();
  const StepOutcome out = driver.step(core::Action{0, 0.2F, 0, 0});
  EXPECT_TRUE(out.ok) << out.message;
}

TEST_F(ArmDriverTest, EmergencyStopIsConfirmedAndBlocksStepsUntilCleared) {
  driver.connect();
  std::string message;
  ASSERT_TRUE(driver.emergencyStop(&message)) << message;
  EXPECT_EQ(fake.state(), ArmStateCode::kStopped);
  EXPECT_FALSE(driver.step(core::Action{0.1F, 0, 0, 0}).ok);
  ASSERT_TRUE(driver.clearError(&message)) << message;
  EXPECT_TRUE(driver.moveHome().ok);
  EXPECT_NEAR(fake.pose().position_mm[0], 400.0F, 0.5F);
  EXPECT_EQ(fake.gripperPosition(), 850);
}

TEST(ArmDriver, ConnectFailsClearlyWithoutAController) {
  int port = 0;
  {
    Listener probe(0);
    port = probe.port();
  }
  DriverConfig c;
  c.robot_ip = "127.0.0.1";
  c.command_port = port;
  c.connect_timeout = 0.05;
  ArmDriver driver(c);
  EXPECT_THROW(driver.connect(), ConnectionError);
}

TEST(DriverConfig, BadRelationsAreRejectedNamingTheKey) {
  DriverConfig c;
  c.box_min[2] = 0.3;
  try {
    c.validate("xarm.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("box_min.z"), std::string::npos) << e.what();
  }
  DriverConfig d;
  d.home = {0.9, 0.0, 0.1};
  EXPECT_THROW(d.validate("xarm.yaml"), ConfigError);
}

}  // namespace
}  // namespace xarm
}  // namespace coder
