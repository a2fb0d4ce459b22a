#include <gtest/gtest.h>

#include <array>

#include "coder/core/error.h"
#include "coder/teleop/joystick_state.h"

namespace coder {
namespace teleop {
namespace {

JoystickEvent roundTrip(const JoystickEvent& e) {
  std::array<std::uint8_t, JoystickEvent::kSize> bytes{};
  e.encode(bytes.data());
  return JoystickEvent::decode(bytes.data());
}

TEST(JoystickEvent, DecodesTheKernelLayout) {
  // struct js_event {u32 time; s16 value; u8 type; u8 number} on little-endian x86.
  const std::array<std::uint8_t, 8> bytes{0x10, 0x27, 0, 0, 0x00, 0x80, 0x02, 0x04};
  const JoystickEvent e = JoystickEvent::decode(bytes.data());
  EXPECT_EQ(e.time_ms, 10000U);
  EXPECT_EQ(e.value, -32768);
  EXPECT_EQ(e.type, JoystickEvent::kAxis);
  EXPECT_EQ(e.number, 4);
  const JoystickEvent back = roundTrip(e);
  EXPECT_EQ(back.value, e.value);
  EXPECT_EQ(back.number, e.number);
}

TEST(JoystickState, AppliesAxisAndButtonEventsIncludingInit) {
  JoystickState s(0.0);
  s.apply({0, 32767, JoystickEvent::kAxis | JoystickEvent::kInit, 1});
  s.apply({5, 1, JoystickEvent::kButton, 4});
  EXPECT_DOUBLE_EQ(s.axis(1), 1.0);
  EXPECT_TRUE(s.button(4));
  EXPECT_FALSE(s.button(0));
  EXPECT_EQ(s.buttonCount(), 5U);
  s.apply({6, 0, JoystickEvent::kButton, 4});
  EXPECT_FALSE(s.button(4));
  EXPECT_DOUBLE_EQ(s.axis(7), 0.0);  // never reported
  EXPECT_FALSE(s.button(20));
}

TEST(JoystickState, DeadzoneReadsZeroAndRescalesTheRest) {
  JoystickState s(0.1);
  s.apply({0, 3000, JoystickEvent::kAxis, 0});  // 0.09 of full scale
  EXPECT_DOUBLE_EQ(s.axis(0), 0.0);
  s.apply({0, -32768, JoystickEvent::kAxis, 0});
  EXPECT_DOUBLE_EQ(s.axis(0), -1.0);
  s.apply({0, 32767, JoystickEvent::kAxis, 0});
  EXPECT_DOUBLE_EQ(s.axis(0), 1.0);
  s.apply({0, static_cast<std::int16_t>(0.55 * 32767), JoystickEvent::kAxis, 0});
  EXPECT_NEAR(s.axis(0), 0.5, 1e-3);
}

TEST(JoystickState, RejectsABadDeadzone) {
  EXPECT_THROW(JoystickState(1.0), InvalidInput);
  EXPECT_THROW(JoystickState(-0.1), InvalidInput);
}

}  // namespace
}  // namespace teleop
}  // namespace coder
