#include <gtest/gtest.h>

#include <vector>

#include "coder/core/error.h"
#include "coder/xarm/commands.h"
#include "coder/xarm/controller_error.h"
#include "coder/xarm/gripper_modbus.h"
#include "coder/xarm/realtime_report.h"

namespace coder {
namespace xarm {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes frame(Request r, std::uint16_t tid = 1) {
  r.transaction_id = tid;
  return FrameCodec::encodeRequest(r);
}

TEST(Commands, SimpleRegistersMatchTheirGoldenFrames) {
  EXPECT_EQ(frame(Commands::motionEnable(true)), (Bytes{0, 1, 0, 2, 0, 3, 0x0B, 8, 1}));
  EXPECT_EQ(frame(Commands::setState(StateCommand::kStop)), (Bytes{0, 1, 0, 2, 0, 2, 12, 4}));
  EXPECT_EQ(frame(Commands::setMode(Mode::kPosition)), (Bytes{0, 1, 0, 2, 0, 2, 19, 0}));
  EXPECT_EQ(frame(Commands::getState()), (Bytes{0, 1, 0, 2, 0, 1, 13}));
  EXPECT_EQ(frame(Commands::cleanError()), (Bytes{0, 1, 0, 2, 0, 1, 16}));
  EXPECT_EQ(frame(Commands::cleanWarning()), (Bytes{0, 1, 0, 2, 0, 1, 17}));
  EXPECT_EQ(frame(Commands::getErrorWarning()), (Bytes{0, 1, 0, 2, 0, 1, 15}));
  EXPECT_EQ(frame(Commands::setFence(true)), (Bytes{0, 1, 0, 2, 0, 2, 59, 1}));
  EXPECT_EQ(frame(Commands::setReducedMode(false)), (Bytes{0, 1, 0, 2, 0, 2, 50, 0}));
}

TEST(Commands, MoveLinePacksNineLittleEndianFloats) {
  Pose p;
  p.position_mm = {1.0F, 2.0F, -1.0F};
  p.rpy_rad = {0.0F, 0.0F, 0.0F};
  const Bytes f = frame(Commands::moveLine(p, 100.0F, 2000.0F));
  ASSERT_EQ(f.size(), 6U + 1U + 36U);
  EXPECT_EQ((Bytes{f[4], f[5], f[6]}), (Bytes{0, 37, 21}));
  EXPECT_EQ((Bytes(f.begin() + 7, f.begin() + 11)), (Bytes{0x00, 0x00, 0x80, 0x3F}));   // 1.0f
  EXPECT_EQ((Bytes(f.begin() + 15, f.begin() + 19)), (Bytes{0x00, 0x00, 0x80, 0xBF}));  // -1.0f
  EXPECT_EQ((Bytes(f.begin() + 31, f.begin() + 35)), (Bytes{0x00, 0x00, 0xC8, 0x42}));  // 100.0f
}

TEST(Commands, BoundaryPacksSixLittleEndianInt32InControllerOrder) {
  Boundary b{570, 230, 200, -200, 250, 15};
  const Bytes f = frame(Commands::setBoundary(b));
  ASSERT_EQ(f.size(), 6U + 1U + 24U);
  EXPECT_EQ(f[6], 52);
  EXPECT_EQ((Bytes(f.begin() + 7, f.begin() + 11)), (Bytes{0x3A, 0x02, 0, 0}));         // 570
  EXPECT_EQ((Bytes(f.begin() + 19, f.begin() + 23)), (Bytes{0x38, 0xFF, 0xFF, 0xFF}));  // -200
}

TEST(Commands, RepliesAreParsedAndShortOnesRejected) {
  Response r;
  r.params = {2};
  EXPECT_EQ(Commands::parseState(r), ArmStateCode::kReady);
  r.params = {9};
  EXPECT_THROW(Commands::parseState(r), ProtocolError);
  r.params = {};
  try {
    Commands::parseState(r);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("get state"), std::string::npos) << e.what();
  }
  r.params = {31, 0};
  EXPECT_EQ(Commands::parseErrorWarning(r)[0], 31);
  ParamWriter w;
  for (float v : {400.0F, -5.0F, 150.0F, 3.14F, 0.0F, 0.5F}) {
    w.f32(v);
  }
  r.params = w.take();
  const Pose p = Commands::parsePose(r);
  EXPECT_FLOAT_EQ(p.position_mm[1], -5.0F);
  EXPECT_FLOAT_EQ(p.rpy_rad[2], 0.5F);
  r.params.resize(23);
  EXPECT_THROW(Commands::parsePose(r), ProtocolError);
  EXPECT_THROW(Commands::parseJoints(r), ProtocolError);
}

TEST(ControllerError, NamesTheCodesOfTheManual) {
  EXPECT_EQ(ControllerError::name(31), "collision");
  EXPECT_EQ(ControllerError::name(35), "safety boundary");
  EXPECT_EQ(ControllerError::name(40), "no IK solution");
  EXPECT_EQ(ControllerError::name(22), "self-collision");
  EXPECT_EQ(ControllerError::name(12), "servo error (12)");
  EXPECT_EQ(ControllerError::name(2), "emergency stop (2)");
  EXPECT_EQ(ControllerError::name(99), "controller error 99");
  const ControllerError e(23, "during the step");
  EXPECT_EQ(e.code(), 23);
  EXPECT_EQ(std::string(e.what()), "xarm controller error 23 (joint limit): during the step");
}

TEST(GripperModbus, FramesFollowModbusRtu) {
  EXPECT_EQ(GripperModbus::enable(true),
            (Bytes{8, 0x10, 0x01, 0x00, 0x00, 0x01, 0x02, 0x00, 0x01}));
  EXPECT_EQ(GripperModbus::setTarget(850),
            (Bytes{8, 0x10, 0x07, 0x00, 0x00, 0x02, 0x04, 0x00, 0x00, 0x03, 0x52}));
  EXPECT_EQ(GripperModbus::readPosition(), (Bytes{8, 0x03, 0x07, 0x02, 0x00, 0x02}));
  EXPECT_THROW(GripperModbus::setTarget(851), InvalidInput);
  EXPECT_THROW(GripperModbus::setTarget(-1), InvalidInput);
  EXPECT_EQ(GripperModbus::parseRead(Bytes{8, 3, 4, 0, 0, 0x01, 0x2C}, 2), 300);
  EXPECT_THROW(GripperModbus::parseRead(Bytes{8, 0x83, 2}, 2), ProtocolError);  // exception reply
  EXPECT_THROW(GripperModbus::parseRead(Bytes{8, 3, 4, 0, 0}, 2), ProtocolError);  // truncated
  EXPECT_THROW(GripperModbus::parseRead(Bytes{7, 3, 4, 0, 0, 0, 1}, 2),
               ProtocolError);  // wrong slave
  EXPECT_THROW(GripperModbus::checkWriteReply(Bytes{8, 0x10, 7}), ProtocolError);
  EXPECT_NO_THROW(GripperModbus::checkWriteReply(Bytes{8, 0x10, 7, 0, 0, 2}));
}

RealtimeReport sampleReport() {
  RealtimeReport r;
  r.state = 1;
  r.mode = 5;
  r.command_count = 513;
  r.joints_rad = {0.1F, 0.2F, 0.3F, 0.4F, 0.5F, 0.6F, 0.7F};
  r.pose.position_mm = {400.0F, -20.0F, 150.0F};
  r.pose.rpy_rad = {3.14F, 0.0F, 0.1F};
  r.torques[6] = -1.5F;
  return r;
}

TEST(RealtimeReport, RoundTripsAndSplitsTheStreamIntoFrames) {
  const Bytes f = sampleReport().encode();
  ASSERT_EQ(f.size(), RealtimeReport::kMinSize);
  EXPECT_EQ((Bytes{f[0], f[1], f[2], f[3], f[4], f[5], f[6]}),
            (Bytes{0, 0, 0, 87, 0x51, 0x02, 0x01}));
  Bytes stream = f;
  stream.insert(stream.end(), f.begin(), f.end());
  ReportParser parser;
  RealtimeReport out;
  parser.feed(stream.data(), 50);  // a frame split across reads
  EXPECT_FALSE(parser.next(&out));
  parser.feed(stream.data() + 50, stream.size() - 50);
  ASSERT_TRUE(parser.next(&out));
  EXPECT_EQ(out.state, 1);
  EXPECT_EQ(out.mode, 5);
  EXPECT_EQ(out.command_count, 513);
  EXPECT_FLOAT_EQ(out.joints_rad[6], 0.7F);
  EXPECT_FLOAT_EQ(out.pose.position_mm[1], -20.0F);
  EXPECT_FLOAT_EQ(out.torques[6], -1.5F);
  ASSERT_TRUE(parser.next(&out));
  EXPECT_FALSE(parser.next(&out));
  EXPECT_EQ(parser.buffered(), 0U);
}

TEST(RealtimeReport, LongerFramesAreAcceptedAndBadLengthsRejected) {
  Bytes f = sampleReport().encode();
  f.resize(f.size() + 40, 0xAA);  // fields that newer firmware appends
  f[3] = static_cast<std::uint8_t>(f.size());
  ReportParser parser;
  parser.feed(f.data(), f.size());
  RealtimeReport out;
  ASSERT_TRUE(parser.next(&out));
  EXPECT_FLOAT_EQ(out.pose.position_mm[0], 400.0F);

  Bytes bad = sampleReport().encode();
  bad[3] = 20;  // shorter than the fixed fields
  parser.feed(bad.data(), bad.size());
  EXPECT_THROW(parser.next(&out), ProtocolError);
  EXPECT_EQ(parser.buffered(), 0U);
  bad[0] = 0x7F;  // two gigabytes
  parser.feed(bad.data(), bad.size());
  EXPECT_THROW(parser.next(&out), ProtocolError);
  EXPECT_THROW(ReportParser::decode(f.data(), f.size() - 1), ProtocolError);
  EXPECT_THROW(ReportParser::decode(f.data(), 3), ProtocolError);
}

}  // namespace
}  // namespace xarm
}  // namespace coder
