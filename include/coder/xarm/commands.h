#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "coder/xarm/frame_codec.h"

namespace coder {
namespace xarm {

/// Controller states reported by get state and the report stream.
enum class ArmStateCode : std::uint8_t {
  kMoving = 1,
  kReady = 2,
  kPaused = 3,
  kStopped = 4,     ///< stopped or in error
  kNeedsStart = 5,  ///< after a mode or configuration change: set state 0
};

/// Values of set state.
enum class StateCommand : std::uint8_t { kStart = 0, kPause = 3, kStop = 4 };

/// Values of set mode.
enum class Mode : std::uint8_t { kPosition = 0, kServo = 1, kCartesianVelocity = 5 };

/// Cartesian pose in the controller's units.
struct Pose {
  std::array<float, 3> position_mm{};  ///< [mm] x, y, z in the base frame
  std::array<float, 3> rpy_rad{};      ///< [rad] roll, pitch, yaw
};

/// Workspace boundary in the controller's units, as register 52 orders it.
struct Boundary {
  std::int32_t x_max = 0, x_min = 0, y_max = 0, y_min = 0, z_max = 0, z_min = 0;  ///< [mm]
};

/// Little-endian parameter packing of the command protocol.
class ParamWriter {
 public:
  ParamWriter& u8(std::uint8_t v);
  ParamWriter& u16be(std::uint16_t v);
  ParamWriter& i32(std::int32_t v);
  ParamWriter& f32(float v);
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Bounds-checked little-endian reading of response parameters.
class ParamReader {
 public:
  /// `what` names the response in error messages.
  ParamReader(const std::vector<std::uint8_t>& bytes, const char* what)
      : bytes_(bytes), what_(what) {}
  /// @throws ProtocolError naming the response when fewer bytes remain.
  std::uint8_t u8();
  std::uint16_t u16be();
  std::int32_t i32();
  float f32();
  /// @throws ProtocolError unless at least `n` bytes are left.
  void need(std::size_t n) const;

 private:
  const std::vector<std::uint8_t>& bytes_;
  const char* what_;
  std::size_t at_ = 0;
};

/// Requests for the registers coder uses and parsers for their replies. The
/// transaction id is left 0 for the client to assign.
class Commands {
 public:
  static Request motionEnable(bool on);  ///< all axes (axis 8)
  static Request setState(StateCommand state);
  static Request getState();
  static Request getErrorWarning();
  static Request cleanError();
  static Request cleanWarning();
  static Request setMode(Mode mode);
  /// Linear move to `target` at `speed` [mm/s] and `acceleration` [mm/s^2].
  static Request moveLine(const Pose& target, float speed, float acceleration,
                          float move_time = 0.0F);
  static Request getTcpPose();
  static Request getJoints();
  static Request setBoundary(const Boundary& box);
  static Request setReducedMode(bool on);
  static Request setFence(bool on);
  /// Tool Modbus-RTU pass-through: `modbus` is the frame without its CRC.
  static Request toolModbus(const std::vector<std::uint8_t>& modbus);

  /// @throws ProtocolError when the reply is too short.
  static ArmStateCode parseState(const Response& r);
  /// @return {error code, warning code}.
  static std::array<std::uint8_t, 2> parseErrorWarning(const Response& r);
  static Pose parsePose(const Response& r);
  static std::array<float, 7> parseJoints(const Response& r);
};

}  // namespace xarm
}  // namespace coder
