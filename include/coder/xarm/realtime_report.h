#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coder/xarm/commands.h"

namespace coder {
namespace xarm {

/// One frame of the 100 Hz real-time report stream (port 30003).
struct RealtimeReport {
  std::uint8_t state = 0;  ///< ArmStateCode value (low nibble of byte 4)
  std::uint8_t mode = 0;   ///< Mode value (high nibble of byte 4)
  std::uint16_t command_count = 0;
  std::array<float, 7> joints_rad{};  ///< [rad]
  Pose pose;                          ///< TCP pose [mm, rad]
  std::array<float, 7> torques{};     ///< [N m]

  /// Layout: u32 total length (big-endian, the whole frame), state/mode byte,
  /// u16 command count (big-endian), 7 + 6 + 7 little-endian fp32.
  static constexpr std::size_t kMinSize = 4 + 1 + 2 + 4 * (7 + 6 + 7);
  /// Longest frame accepted; controllers append fields after the torques.
  static constexpr std::size_t kMaxSize = 4096;

  std::vector<std::uint8_t> encode() const;  ///< a kMinSize frame (fake controller)
};

/// Splits the report byte stream into frames. Frames longer than kMinSize are
/// accepted and their extra fields skipped.
class ReportParser {
 public:
  /// Appends received bytes.
  void feed(const std::uint8_t* data, std::size_t size);
  /// Takes the next complete frame. @return false when none is complete.
  /// @throws ProtocolError (and drops the buffered bytes) when the length
  ///         field is below kMinSize or above kMaxSize.
  bool next(RealtimeReport* out);
  std::size_t buffered() const { return buffer_.size(); }

  /// Decodes exactly one frame. @throws ProtocolError when `size` differs
  /// from the length field or the field is out of range.
  static RealtimeReport decode(const std::uint8_t* data, std::size_t size);

 private:
  std::vector<std::uint8_t> buffer_;
};

}  // namespace xarm
}  // namespace coder
