#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coder/core/error.h"

namespace coder {
namespace xarm {

/// A frame from or to the controller violates the protocol. The message says
/// which field and what was expected.
class ProtocolError : public Error {
 public:
  explicit ProtocolError(const std::string& message) : Error(message) {}
};

/// Command registers of the controller's TCP protocol (port 502).
enum class Register : std::uint8_t {
  kMotionEnable = 11,
  kSetState = 12,
  kGetState = 13,
  kGetErrorWarning = 15,
  kCleanError = 16,
  kCleanWarning = 17,
  kSetMode = 19,
  kMoveLine = 21,
  kGetTcpPose = 41,
  kGetJoints = 42,
  kReducedMode = 50,
  kWorkspaceBoundary = 52,
  kFence = 59,
  kToolModbus = 124,
};

/// Bits of the status byte that follows the register in every response.
struct StatusBits {
  static constexpr std::uint8_t kCannotMove = 0x10;
  static constexpr std::uint8_t kWarning = 0x20;
  static constexpr std::uint8_t kError = 0x40;
};

struct Request {
  std::uint16_t transaction_id = 0;
  std::uint8_t reg = 0;
  std::vector<std::uint8_t> params;
};

struct Response {
  std::uint16_t transaction_id = 0;
  std::uint8_t reg = 0;
  std::uint8_t status = 0;
  std::vector<std::uint8_t> params;
};

/// Framing of the command protocol: a big-endian header of transaction id,
/// protocol id 0x0002 and length (bytes that follow it), then the register,
/// (in responses) the status byte, and the parameters.
class FrameCodec {
 public:
  static constexpr std::uint16_t kProtocolId = 0x0002;
  static constexpr std::size_t kHeaderSize = 6;
  /// Largest length field accepted; longer frames are rejected, not buffered.
  static constexpr std::size_t kMaxLength = 1024;

  /// Bytes of a request frame. @throws ProtocolError when params are too long.
  static std::vector<std::uint8_t> encodeRequest(const Request& request);

  /// Bytes of a response frame (used by the fake controller in tests).
  static std::vector<std::uint8_t> encodeResponse(const Response& response);

  /// Decodes one response from the start of `data`.
  /// @return bytes consumed, or 0 when `data` holds only part of a frame.
  /// @throws ProtocolError for a wrong protocol id or a length field that is
  ///         too small or above kMaxLength; nothing past `size` is read.
  static std::size_t decodeResponse(const std::uint8_t* data, std::size_t size, Response* out);

  /// Same for requests (the fake controller's side).
  static std::size_t decodeRequest(const std::uint8_t* data, std::size_t size, Request* out);
};

}  // namespace xarm
}  // namespace coder
