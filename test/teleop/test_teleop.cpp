#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "coder/core/error.h"
#include "coder/teleop/joystick_device.h"
#include "coder/teleop/teleop.h"

namespace coder {
namespace teleop {
namespace {

JoystickEvent button(int number, bool pressed) {
  JoystickEvent e;
  e.type = JoystickEvent::kButton;
  e.number = static_cast<std::uint8_t>(number);
  e.value = pressed ? 1 : 0;
  return e;
}

JoystickEvent axis(int number, std::int16_t value) {
  JoystickEvent e;
  e.type = JoystickEvent::kAxis;
  e.number = static_cast<std::uint8_t>(number);
  e.value = value;
  return e;
}

TEST(Teleop, NothingMovesWithoutTheDeadman) {
  Teleop teleop{TeleopMapping{}};
  JoystickState js(0.05);
  js.apply(axis(1, -32767));  // left stick fully forward
  const TeleopOutput out = teleop.update(js);
  EXPECT_FALSE(out.deadman);
  EXPECT_FALSE(out.send);
}

TEST(Teleop, SticksDriveTheArmWhileHeldAndReleaseSendsOneZeroAction) {
  Teleop teleop{TeleopMapping{}};
  JoystickState js(0.05);
  js.apply(button(4, true));  // LB deadman
  js.apply(axis(1, -32767));  // forward -> +x
  js.apply(axis(0, 16384));   // right -> -y
  js.apply(axis(4, 0));
  TeleopOutput out = teleop.update(js);
  ASSERT_TRUE(out.send);
  EXPECT_NEAR(out.action.dx, 1.0F, 1e-4);
  EXPECT_NEAR(out.action.dy, -(0.5 - 0.05) / 0.95, 1e-3);
  EXPECT_FLOAT_EQ(out.action.dz, 0.0F);
  EXPECT_FLOAT_EQ(out.action.gripper, 1.0F);  // open until X is pressed
  EXPECT_NO_THROW(out.action.validate());

  js.apply(button(4, false));
  out = teleop.update(js);
  ASSERT_TRUE(out.send);
  EXPECT_FLOAT_EQ(out.action.dx, 0.0F);
  EXPECT_FLOAT_EQ(out.action.dy, 0.0F);
  out = teleop.update(js);
  EXPECT_FALSE(out.send);  // exactly one
}

TEST(Teleop, GripperPersistsAndButtonsActOncePerPress) {
  Teleop teleop{TeleopMapping{}};
  JoystickState js(0.05);
  js.apply(button(2, true));  // X: close
  js.apply(button(7, true));  // Start
  TeleopOutput out = teleop.update(js);
  EXPECT_TRUE(out.start);
  EXPECT_FLOAT_EQ(teleop.gripper(), -1.0F);
  js.apply(button(2, false));
  out = teleop.update(js);
  EXPECT_FALSE(out.start);  // still held: no second start
  EXPECT_FLOAT_EQ(teleop.gripper(), -1.0F);
  js.apply(button(1, true));  // B: success
  js.apply(button(7, false));
  out = teleop.update(js);
  EXPECT_TRUE(out.success);
  js.apply(button(3, true));  // Y: open
  teleop.update(js);
  EXPECT_FLOAT_EQ(teleop.gripper(), 1.0F);
}

TEST(TeleopMapping, LoadsTheXboxFileAndRejectsUnknownKeys) {
  const TeleopMapping m =
      TeleopMapping::load(std::string(CODER_SOURCE_DIR) + "/config/joystick/xbox.yaml");
  EXPECT_EQ(m.deadman_button, 4);
  EXPECT_EQ(m.axes[2], 4);
  const std::string path = "/tmp/coder_test_joystick_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "deadman: 4\n";
  try {
    TeleopMapping::load(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("deadman"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(JoystickDevice, ReadsEventsFromAPipeAndReopensALostDevice) {
  const std::string path = "/tmp/coder_test_js_" + std::to_string(::getpid());
  std::remove(path.c_str());
  JoystickDevice device(path, 0.01);
  EXPECT_TRUE(device.poll(0.0).empty());
  EXPECT_NE(device.lastMessage().find("cannot open " + path), std::string::npos)
      << device.lastMessage();

  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  auto waitOpen = [&] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!device.isOpen() && std::chrono::steady_clock::now() < deadline) {
      device.poll(0.005);
    }
    return device.isOpen();
  };
  ASSERT_TRUE(waitOpen());
  const int writer = ::open(path.c_str(), O_WRONLY);
  ASSERT_GE(writer, 0);
  std::array<std::uint8_t, 8 * 2 + 3> bytes{};
  button(4, true).encode(bytes.data());
  axis(1, -20000).encode(bytes.data() + 8);
  ASSERT_EQ(::write(writer, bytes.data(), bytes.size()),
            static_cast<ssize_t>(bytes.size()));  // 3 stray bytes
  std::vector<JoystickEvent> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    for (const auto& e : device.poll(0.01)) {
      got.push_back(e);
    }
  }
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].number, 4);
  EXPECT_EQ(got[1].value, -20000);

  ::close(writer);  // the controller is unplugged
  const auto lost_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (device.lastMessage().find("lost") == std::string::npos &&
         std::chrono::steady_clock::now() < lost_deadline) {
    device.poll(0.01);
  }
  EXPECT_NE(device.lastMessage().find("lost"), std::string::npos) << device.lastMessage();
  EXPECT_TRUE(waitOpen());  // and comes back
  std::remove(path.c_str());
}

}  // namespace
}  // namespace teleop
}  // namespace coder
