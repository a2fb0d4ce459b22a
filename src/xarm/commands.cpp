#include "coder/xarm/commands.h"

#include <cstring>
#include <string>

namespace coder {
namespace xarm {

ParamWriter& ParamWriter::u8(std::uint8_t v) {
  bytes_.push_back(v);
  return *this;
}

ParamWriter& ParamWriter::u16be(std::uint16_t v) {
  bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  bytes_.push_back(static_cast<std::uint8_t>(v & 0xFFU));
  return *this;
}

ParamWriter& ParamWriter::i32(std::int32_t v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, 4);
  for (int i = 0; i < 4; ++i) {
    bytes_.push_back(static_cast<std::uint8_t>((u >> (8 * i)) & 0xFFU));
  }
  return *this;
}

ParamWriter& ParamWriter::f32(float v) {
  std::int32_t i = 0;
  std::memcpy(&i, &v, 4);
  return i32(i);
}

void ParamReader::need(std::size_t n) const {
  if (bytes_.size() < at_ + n) {
    throw ProtocolError(std::string("xarm ") + what_ + " reply: " + std::to_string(bytes_.size()) +
                        " parameter bytes, expected at least " + std::to_string(at_ + n));
  }
}

std::uint8_t ParamReader::u8() {
  need(1);
  return bytes_[at_++];
}

std::uint16_t ParamReader::u16be() {
  need(2);
  const auto v = static_cast<std::uint16_t>((bytes_[at_] << 8) | bytes_[at_ + 1]);
  at_ += 2;
  return v;
}

std::int32_t ParamReader::i32() {
  need(4);
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) {
    u |= static_cast<std::uint32_t>(bytes_[at_ + i]) << (8 * i);
  }
  at_ += 4;
  std::int32_t v = 0;
  std::memcpy(&v, &u, 4);
  return v;
}

float ParamReader::f32() {
  const std::int32_t i = i32();
  float v = 0.0F;
  std::memcpy(&v, &i, 4);
  return v;
}

namespace {

Request make(Register reg, std::vector<std::uint8_t> params = {}) {
  Request r;
  r.reg = static_cast<std::uint8_t>(reg);
  r.params = std::move(params);
  return r;
}

}  // namespace

Request Commands::motionEnable(bool on) {
  return make(Register::kMotionEnable, {8, static_cast<std::uint8_t>(on ? 1 : 0)});
}

Request Commands::setState(StateCommand state) {
  return make(Register::kSetState, {static_cast<std::uint8_t>(state)});
}

Request Commands::getState() { return make(Register::kGetState); }
Request Commands::getErrorWarning() { return make(Register::kGetErrorWarning); }
Request Commands::cleanError() { return make(Register::kCleanError); }
Request Commands::cleanWarning() { return make(Register::kCleanWarning); }

Request Commands::setMode(Mode mode) {
  return make(Register::kSetMode, {static_cast<std::uint8_t>(mode)});
}

Request Commands::moveLine(const Pose& target, float speed, float acceleration, float move_time) {
  ParamWriter w;
  for (float v : target.position_mm) {
    w.f32(v);
  }
  for (float v : target.rpy_rad) {
    w.f32(v);
  }
  w.f32(speed).f32(acceleration).f32(move_time);
  return make(Register::kMoveLine, w.take());
}

Request Commands::getTcpPose() { return make(Register::kGetTcpPose); }
Request Commands::getJoints() { return make(Register::kGetJoints); }

Request Commands::setBoundary(const Boundary& b) {
  ParamWriter w;
  w.i32(b.x_max).i32(b.x_min).i32(b.y_max).i32(b.y_min).i32(b.z_max).i32(b.z_min);
  return make(Register::kWorkspaceBoundary, w.take());
}

Request Commands::setReducedMode(bool on) {
  return make(Register::kReducedMode, {static_cast<std::uint8_t>(on ? 1 : 0)});
}

Request Commands::setFence(bool on) {
  return make(Register::kFence, {static_cast<std::uint8_t>(on ? 1 : 0)});
}

Request Commands::toolModbus(const std::vector<std::uint8_t>& modbus) {
  return make(Register::kToolModbus, modbus);
}

ArmStateCode Commands::parseState(const Response& r) {
  ParamReader in(r.params, "get state");
  const std::uint8_t s = in.u8();
  if (s < 1 || s > 5) {
    throw ProtocolError("xarm get state reply: state " + std::to_string(s) +
                        " is none of 1 moving, 2 ready, 3 paused, 4 stopped, 5 needs start");
  }
  return static_cast<ArmStateCode>(s);
}

std::array<std::uint8_t, 2> Commands::parseErrorWarning(const Response& r) {
  ParamReader in(r.params, "get error/warning");
  const std::uint8_t error = in.u8();
  return {error, in.u8()};
}

Pose Commands::parsePose(const Response& r) {
  ParamReader in(r.params, "get TCP pose");
  Pose p;
  for (float& v : p.position_mm) {
    v = in.f32();
  }
  for (float& v : p.rpy_rad) {
    v = in.f32();
  }
  return p;
}

std::array<float, 7> Commands::parseJoints(const Response& r) {
  ParamReader in(r.params, "get joints");
  std::array<float, 7> q{};
  for (float& v : q) {
    v = in.f32();
  }
  return q;
}

}  // namespace xarm
}  // namespace coder
