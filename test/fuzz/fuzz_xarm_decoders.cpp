// libFuzzer target for every decoder of bytes that come from the controller:
// command frames, real-time reports, gripper Modbus replies and register
// replies. Rejections are ProtocolError / InvalidInput; anything else (a
// crash, an out-of-bounds read under AddressSanitizer, another exception)
// is a bug. Built and run by `make fuzz`.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coder/core/error.h"
#include "coder/xarm/commands.h"
#include "coder/xarm/frame_codec.h"
#include "coder/xarm/gripper_modbus.h"
#include "coder/xarm/realtime_report.h"

namespace {

using coder::xarm::Commands;
using coder::xarm::FrameCodec;
using coder::xarm::GripperModbus;
using coder::xarm::ProtocolError;

void frames(const std::uint8_t* data, std::size_t size) {
  std::size_t at = 0;
  try {
    coder::xarm::Response r;
    std::size_t used = 0;
    while (at < size && (used = FrameCodec::decodeResponse(data + at, size - at, &r)) > 0) {
      at += used;
      // Every register parser on whatever parameters arrived.
      try {
        Commands::parseState(r);
      } catch (const ProtocolError&) {
      }
      try {
        Commands::parseErrorWarning(r);
        Commands::parsePose(r);
        Commands::parseJoints(r);
      } catch (const ProtocolError&) {
      }
      try {
        GripperModbus::checkWriteReply(r.params);
      } catch (const ProtocolError&) {
      }
      try {
        GripperModbus::parseRead(r.params, 1 + (r.reg & 1));
      } catch (const ProtocolError&) {
      }
    }
  } catch (const ProtocolError&) {
  }
  try {
    coder::xarm::Request q;
    FrameCodec::decodeRequest(data, size, &q);
  } catch (const ProtocolError&) {
  }
}

void reports(const std::uint8_t* data, std::size_t size) {
  coder::xarm::ReportParser parser;
  // Feed in two uneven pieces, as TCP may deliver them.
  const std::size_t split = size == 0 ? 0 : data[0] % (size + 1);
  coder::xarm::RealtimeReport r;
  try {
    parser.feed(data, split);
    while (parser.next(&r)) {
    }
    parser.feed(data + split, size - split);
    while (parser.next(&r)) {
    }
  } catch (const ProtocolError&) {
  }
  try {
    coder::xarm::ReportParser::decode(data, size);
  } catch (const ProtocolError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  frames(data, size);
  reports(data, size);
  return 0;
}
