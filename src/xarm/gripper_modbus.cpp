#include "coder/xarm/gripper_modbus.h"

#include <string>

#include "coder/core/error.h"

namespace coder {
namespace xarm {

namespace {

void putU16(std::vector<std::uint8_t>* out, std::uint16_t v) {
  out->push_back(static_cast<std::uint8_t>(v >> 8));
  out->push_back(static_cast<std::uint8_t>(v & 0xFFU));
}

void checkHead(const std::vector<std::uint8_t>& reply, std::uint8_t function, const char* what) {
  if (reply.size() < 2) {
    throw ProtocolError(std::string("xarm gripper ") + what + " reply: " +
                        std::to_string(reply.size()) + " bytes, too short for a Modbus frame");
  }
  if (reply[0] != GripperModbus::kSlaveId) {
    throw ProtocolError(std::string("xarm gripper ") + what + " reply from slave " +
                        std::to_string(reply[0]) + ", expected " +
                        std::to_string(GripperModbus::kSlaveId));
  }
  if (reply[1] == (function | 0x80U)) {
    throw ProtocolError(std::string("xarm gripper ") + what + ": Modbus exception " +
                        (reply.size() > 2 ? std::to_string(reply[2]) : std::string("(no code)")));
  }
  if (reply[1] != function) {
    throw ProtocolError(std::string("xarm gripper ") + what + " reply has function " +
                        std::to_string(reply[1]) + ", expected " + std::to_string(function));
  }
}

}  // namespace

std::vector<std::uint8_t> GripperModbus::write(std::uint16_t address,
                                               const std::vector<std::uint16_t>& values) {
  std::vector<std::uint8_t> f{kSlaveId, kWriteMultiple};
  putU16(&f, address);
  putU16(&f, static_cast<std::uint16_t>(values.size()));
  f.push_back(static_cast<std::uint8_t>(2 * values.size()));
  for (std::uint16_t v : values) {
    putU16(&f, v);
  }
  return f;
}

std::vector<std::uint8_t> GripperModbus::read(std::uint16_t address, std::uint16_t count) {
  std::vector<std::uint8_t> f{kSlaveId, kReadHolding};
  putU16(&f, address);
  putU16(&f, count);
  return f;
}

std::vector<std::uint8_t> GripperModbus::enable(bool on) {
  return write(kEnable, {static_cast<std::uint16_t>(on ? 1 : 0)});
}

std::vector<std::uint8_t> GripperModbus::setPositionMode() { return write(kMode, {0}); }

std::vector<std::uint8_t> GripperModbus::setSpeed(std::uint16_t speed) {
  return write(kSpeed, {speed});
}

std::vector<std::uint8_t> GripperModbus::setTarget(std::int32_t position) {
  if (position < kClosed || position > kOpen) {
    throw InvalidInput("xarm gripper target " + std::to_string(position) + " outside [" +
                       std::to_string(kClosed) + ", " + std::to_string(kOpen) + "]");
  }
  const auto u = static_cast<std::uint32_t>(position);
  return write(kTargetPosition,
               {static_cast<std::uint16_t>(u >> 16), static_cast<std::uint16_t>(u & 0xFFFFU)});
}

std::vector<std::uint8_t> GripperModbus::readPosition() { return read(kCurrentPosition, 2); }

std::vector<std::uint8_t> GripperModbus::readError() { return read(kError, 1); }

void GripperModbus::checkWriteReply(const std::vector<std::uint8_t>& reply) {
  checkHead(reply, kWriteMultiple, "write");
  if (reply.size() < 6) {
    throw ProtocolError("xarm gripper write reply: " + std::to_string(reply.size()) +
                        " bytes, expected 6 (slave, function, address, count)");
  }
}

std::int32_t GripperModbus::parseRead(const std::vector<std::uint8_t>& reply, int registers) {
  checkHead(reply, kReadHolding, "read");
  const std::size_t bytes = 2U * static_cast<std::size_t>(registers);
  if (reply.size() < 3 || reply[2] != bytes || reply.size() < 3 + bytes) {
    throw ProtocolError("xarm gripper read reply: expected " + std::to_string(bytes) +
                        " data bytes, got a " + std::to_string(reply.size()) + "-byte frame");
  }
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    v = (v << 8) | reply[3 + i];
  }
  if (registers == 1) {
    return static_cast<std::int32_t>(static_cast<std::int16_t>(v));
  }
  return static_cast<std::int32_t>(v);
}

}  // namespace xarm
}  // namespace coder
