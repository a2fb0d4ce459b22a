#include "coder/xarm/realtime_report.h"

#include <string>

namespace coder {
namespace xarm {

namespace {

std::uint32_t lengthField(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | p[3];
}

void checkLength(std::uint32_t length) {
  if (length < RealtimeReport::kMinSize || length > RealtimeReport::kMaxSize) {
    throw ProtocolError("xarm real-time report: length field " + std::to_string(length) +
                        " outside [" + std::to_string(RealtimeReport::kMinSize) + ", " +
                        std::to_string(RealtimeReport::kMaxSize) + "]");
  }
}

}  // namespace

std::vector<std::uint8_t> RealtimeReport::encode() const {
  ParamWriter w;
  const auto n = static_cast<std::uint32_t>(kMinSize);
  w.u8(static_cast<std::uint8_t>(n >> 24)).u8(static_cast<std::uint8_t>(n >> 16));
  w.u8(static_cast<std::uint8_t>(n >> 8)).u8(static_cast<std::uint8_t>(n));
  w.u8(static_cast<std::uint8_t>((state & 0x0FU) | ((mode & 0x0FU) << 4))).u16be(command_count);
  for (float v : joints_rad) {
    w.f32(v);
  }
  for (float v : pose.position_mm) {
    w.f32(v);
  }
  for (float v : pose.rpy_rad) {
    w.f32(v);
  }
  for (float v : torques) {
    w.f32(v);
  }
  return w.take();
}

RealtimeReport ReportParser::decode(const std::uint8_t* data, std::size_t size) {
  if (size < 4) {
    throw ProtocolError("xarm real-time report: " + std::to_string(size) +
                        " bytes, shorter than its length field");
  }
  const std::uint32_t length = lengthField(data);
  checkLength(length);
  if (length != size) {
    throw ProtocolError("xarm real-time report: length field " + std::to_string(length) +
                        " but the frame has " + std::to_string(size) + " bytes");
  }
  const std::vector<std::uint8_t> body(data + 4, data + size);
  ParamReader in(body, "real-time report");
  RealtimeReport r;
  const std::uint8_t sm = in.u8();
  r.state = sm & 0x0FU;
  r.mode = static_cast<std::uint8_t>(sm >> 4);
  r.command_count = in.u16be();
  for (float& v : r.joints_rad) {
    v = in.f32();
  }
  for (float& v : r.pose.position_mm) {
    v = in.f32();
  }
  for (float& v : r.pose.rpy_rad) {
    v = in.f32();
  }
  for (float& v : r.torques) {
    v = in.f32();
  }
  return r;
}

void ReportParser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
}

bool ReportParser::next(RealtimeReport* out) {
  if (buffer_.size() < 4) {
    return false;
  }
  const std::uint32_t length = lengthField(buffer_.data());
  try {
    checkLength(length);
  } catch (const ProtocolError&) {
    buffer_.clear();  // the stream lost its framing; resynchronise on the next connection
    throw;
  }
  if (buffer_.size() < length) {
    return false;
  }
  *out = decode(buffer_.data(), length);
  buffer_.erase(buffer_.begin(), buffer_.begin() + length);
  return true;
}

}  // namespace xarm
}  // namespace coder
