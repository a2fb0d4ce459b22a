#include <gtest/gtest.h>

#include <vector>

#include "coder/xarm/frame_codec.h"

namespace coder {
namespace xarm {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(FrameCodec, MotionEnableAllMatchesTheGoldenBytes) {
  Request r;
  r.transaction_id = 1;
  r.reg = static_cast<std::uint8_t>(Register::kMotionEnable);
  r.params = {8, 1};  // axis 8 = all joints, on
  EXPECT_EQ(FrameCodec::encodeRequest(r),
            (Bytes{0x00, 0x01, 0x00, 0x02, 0x00, 0x03, 0x0B, 0x08, 0x01}));
}

TEST(FrameCodec, ResponseRoundTrip) {
  Response r;
  r.transaction_id = 0xBEEF;
  r.reg = static_cast<std::uint8_t>(Register::kGetState);
  r.status = StatusBits::kWarning;
  r.params = {2};
  const Bytes frame = FrameCodec::encodeResponse(r);
  EXPECT_EQ(frame, (Bytes{0xBE, 0xEF, 0x00, 0x02, 0x00, 0x03, 13, 0x20, 2}));
  Response out;
  EXPECT_EQ(FrameCodec::decodeResponse(frame.data(), frame.size(), &out), frame.size());
  EXPECT_EQ(out.transaction_id, 0xBEEF);
  EXPECT_EQ(out.reg, 13);
  EXPECT_EQ(out.status, 0x20);
  EXPECT_EQ(out.params, Bytes{2});
}

TEST(FrameCodec, PartialFramesNeedMoreBytesAndReadNothingBeyond) {
  Response r;
  r.reg = 41;
  r.params.assign(24, 0x11);
  const Bytes frame = FrameCodec::encodeResponse(r);
  Response out;
  for (std::size_t n = 0; n < frame.size(); ++n) {
    // A copy of exactly n bytes: reading past it would be caught by ASan/valgrind.
    const Bytes prefix(frame.begin(), frame.begin() + static_cast<long>(n));
    EXPECT_EQ(FrameCodec::decodeResponse(prefix.data(), prefix.size(), &out), 0U) << n;
  }
}

TEST(FrameCodec, RejectsWrongProtocolId) {
  const Bytes frame{0, 1, 0, 9, 0, 2, 13, 0};
  Response out;
  try {
    FrameCodec::decodeResponse(frame.data(), frame.size(), &out);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("protocol id 9, expected 2"), std::string::npos);
  }
}

TEST(FrameCodec, RejectsOversizedAndUndersizedLengths) {
  const Bytes huge{0, 1, 0, 2, 0xFF, 0xFF};
  const Bytes tiny{0, 1, 0, 2, 0, 1, 13};
  Response out;
  EXPECT_THROW(FrameCodec::decodeResponse(huge.data(), huge.size(), &out), ProtocolError);
  EXPECT_THROW(FrameCodec::decodeResponse(tiny.data(), tiny.size(), &out), ProtocolError);
  Request big;
  big.params.assign(FrameCodec::kMaxLength, 0);
  EXPECT_THROW(FrameCodec::encodeRequest(big), ProtocolError);
}

TEST(FrameCodec, DecodesBackToBackFrames) {
  Response a;
  a.transaction_id = 1;
  a.reg = 12;
  Response b;
  b.transaction_id = 2;
  b.reg = 13;
  b.params = {4};
  Bytes stream = FrameCodec::encodeResponse(a);
  const Bytes second = FrameCodec::encodeResponse(b);
  stream.insert(stream.end(), second.begin(), second.end());
  Response out;
  const std::size_t first = FrameCodec::decodeResponse(stream.data(), stream.size(), &out);
  EXPECT_EQ(out.transaction_id, 1);
  EXPECT_EQ(FrameCodec::decodeResponse(stream.data() + first, stream.size() - first, &out),
            second.size());
  EXPECT_EQ(out.transaction_id, 2);
  EXPECT_EQ(out.params, Bytes{4});
}

TEST(FrameCodec, RequestRoundTrip) {
  Request r;
  r.transaction_id = 77;
  r.reg = static_cast<std::uint8_t>(Register::kSetMode);
  r.params = {0};
  const Bytes frame = FrameCodec::encodeRequest(r);
  Request out;
  EXPECT_EQ(FrameCodec::decodeRequest(frame.data(), frame.size(), &out), frame.size());
  EXPECT_EQ(out.transaction_id, 77);
  EXPECT_EQ(out.reg, 19);
  EXPECT_EQ(out.params, Bytes{0});
}

}  // namespace
}  // namespace xarm
}  // namespace coder
