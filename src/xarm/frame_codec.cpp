#include "coder/xarm/frame_codec.h"

namespace coder {
namespace xarm {

namespace {

void putU16(std::vector<std::uint8_t>* out, std::uint16_t v) {
  out->push_back(static_cast<std::uint8_t>(v >> 8));
  out->push_back(static_cast<std::uint8_t>(v & 0xFFU));
}

std::uint16_t getU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((static_cast<unsigned>(p[0]) << 8) | p[1]);
}

std::vector<std::uint8_t> encode(std::uint16_t tid, std::uint8_t reg, const std::uint8_t* status,
                                 const std::vector<std::uint8_t>& params) {
  const std::size_t length = 1 + (status != nullptr ? 1 : 0) + params.size();
  if (length > FrameCodec::kMaxLength) {
    throw ProtocolError("xarm frame for register " + std::to_string(reg) + ": " +
                        std::to_string(params.size()) + " parameter bytes exceed the limit of " +
                        std::to_string(FrameCodec::kMaxLength) + " bytes per frame");
  }
  std::vector<std::uint8_t> out;
  out.reserve(FrameCodec::kHeaderSize + length);
  putU16(&out, tid);
  putU16(&out, FrameCodec::kProtocolId);
  putU16(&out, static_cast<std::uint16_t>(length));
  out.push_back(reg);
  if (status != nullptr) {
    out.push_back(*status);
  }
  out.insert(out.end(), params.begin(), params.end());
  return out;
}

// Validates the header and returns the length field, or 0 for "need more".
std::size_t checkHeader(const std::uint8_t* data, std::size_t size, std::size_t min_length,
                        const char* what) {
  if (size < FrameCodec::kHeaderSize) {
    return 0;
  }
  const std::uint16_t protocol = getU16(data + 2);
  if (protocol != FrameCodec::kProtocolId) {
    throw ProtocolError(std::string("xarm ") + what + ": protocol id " + std::to_string(protocol) +
                        ", expected " + std::to_string(FrameCodec::kProtocolId));
  }
  const std::size_t length = getU16(data + 4);
  if (length < min_length) {
    throw ProtocolError(std::string("xarm ") + what + ": length field " + std::to_string(length) +
                        " is shorter than the " + std::to_string(min_length) +
                        " bytes every such frame has");
  }
  if (length > FrameCodec::kMaxLength) {
    throw ProtocolError(std::string("xarm ") + what + ": length field " + std::to_string(length) +
                        " exceeds the limit of " + std::to_string(FrameCodec::kMaxLength));
  }
  return length;
}

}  // namespace

std::vector<std::uint8_t> FrameCodec::encodeRequest(const Request& request) {
  return encode(request.transaction_id, request.reg, nullptr, request.params);
}

std::vector<std::uint8_t> FrameCodec::encodeResponse(const Response& response) {
  return encode(response.transaction_id, response.reg, &response.status, response.params);
}

std::size_t FrameCodec::decodeResponse(const std::uint8_t* data, std::size_t size, Response* out) {
  const std::size_t length = checkHeader(data, size, 2, "response");
  if (length == 0 || size < kHeaderSize + length) {
    return 0;
  }
  out->transaction_id = getU16(data);
  out->reg = data[kHeaderSize];
  out->status = data[kHeaderSize + 1];
  out->params.assign(data + kHeaderSize + 2, data + kHeaderSize + length);
  return kHeaderSize + length;
}

std::size_t FrameCodec::decodeRequest(const std::uint8_t* data, std::size_t size, Request* out) {
  const std::size_t length = checkHeader(data, size, 1, "request");
  if (length == 0 || size < kHeaderSize + length) {
    return 0;
  }
  out->transaction_id = getU16(data);
  out->reg = data[kHeaderSize];
  out->params.assign(data + kHeaderSize + 1, data + kHeaderSize + length);
  return kHeaderSize + length;
}

}  // namespace xarm
}  // namespace coder
