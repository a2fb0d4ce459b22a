#pragma once

#include <cstdint>
#include <vector>

#include "coder/xarm/frame_codec.h"

namespace coder {
namespace xarm {

/// Modbus-RTU frames for the xArm gripper behind the tool pass-through
/// (register 124): slave id 8, holding registers 0x0100 enable, 0x0101 mode,
/// 0x0303 speed, 0x0700 target position (int32), 0x0702 current position,
/// 0x000F error. Positions run 0 (closed) .. 850 (open). Frames exclude the
/// CRC, which the controller adds; multi-register values are big-endian.
class GripperModbus {
 public:
  static constexpr std::uint8_t kSlaveId = 8;
  static constexpr std::uint8_t kReadHolding = 0x03;
  static constexpr std::uint8_t kWriteMultiple = 0x10;
  static constexpr std::uint16_t kEnable = 0x0100;
  static constexpr std::uint16_t kMode = 0x0101;
  static constexpr std::uint16_t kSpeed = 0x0303;
  static constexpr std::uint16_t kTargetPosition = 0x0700;
  static constexpr std::uint16_t kCurrentPosition = 0x0702;
  static constexpr std::uint16_t kError = 0x000F;
  static constexpr std::int32_t kClosed = 0;
  static constexpr std::int32_t kOpen = 850;

  static std::vector<std::uint8_t> enable(bool on);
  static std::vector<std::uint8_t> setPositionMode();
  static std::vector<std::uint8_t> setSpeed(std::uint16_t speed);
  /// @throws InvalidInput when `position` lies outside [kClosed, kOpen].
  static std::vector<std::uint8_t> setTarget(std::int32_t position);
  static std::vector<std::uint8_t> readPosition();
  static std::vector<std::uint8_t> readError();

  /// Checks a write reply (echo of address and count). @throws ProtocolError
  /// for a Modbus exception or a reply that does not match the request.
  static void checkWriteReply(const std::vector<std::uint8_t>& reply);
  /// Value of a read of `registers` (1 or 2) registers. @throws ProtocolError.
  static std::int32_t parseRead(const std::vector<std::uint8_t>& reply, int registers);

  /// Builds a write of 16-bit `values` from `address` on (fake controller too).
  static std::vector<std::uint8_t> write(std::uint16_t address,
                                         const std::vector<std::uint16_t>& values);
  static std::vector<std::uint8_t> read(std::uint16_t address, std::uint16_t count);
};

}  // namespace xarm
}  // namespace coder
