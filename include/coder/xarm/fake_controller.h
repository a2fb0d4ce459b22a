#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "coder/xarm/commands.h"
#include "coder/xarm/socket.h"

namespace coder {
namespace xarm {

struct FakeControllerOptions {
  int command_port = 0;  ///< 0 picks a free port (see commandPort())
  int report_port = 0;
  Pose home;                   ///< initial TCP pose [mm, rad]
  double report_rate = 100.0;  ///< [Hz] real-time report frames, also the motion tick
};

/// A stand-in for the xArm controller on loopback: speaks the command
/// protocol (the registers in Commands, several clients at once), streams
/// real-time reports, keeps a simulated TCP pose that moves toward move-line targets at the
/// commanded speed, a gripper behind the tool Modbus, the workspace boundary (a target outside it
/// with the fence on raises error 35), and the state machine (stop -> 4, mode change -> 5, set
/// state 0 -> ready). Faults can be injected to test clients.
class FakeController {
 public:
  explicit FakeController(FakeControllerOptions options = {});
  ~FakeController();
  FakeController(const FakeController&) = delete;
  FakeController& operator=(const FakeController&) = delete;

  int commandPort() const;
  int reportPort() const;

  // Fault injection.
  /// Closes every open connection (command and report) and serves nothing
  /// for `outage`, as when a cable is pulled; the arm keeps its motion.
  void dropConnections(std::chrono::milliseconds outage = std::chrono::milliseconds(500));
  /// Delays every reply by `delay` until called again with zero.
  void stallReplies(std::chrono::milliseconds delay);
  /// Raises a controller error: state 4, the error bit in every reply.
  void injectError(int code);
  /// The next reply is sent with a wrong protocol id.
  void sendMalformedReply();
  /// The next report frame has an impossible length field.
  void sendMalformedReport();

  // What the fake arm is doing.
  Pose pose() const;
  ArmStateCode state() const;
  int errorCode() const;
  std::int32_t gripperPosition() const;
  Boundary boundary() const;
  bool fenceOn() const;
  bool motionEnabled() const;
  std::uint64_t requests() const;
  std::uint64_t moveCommands() const;

 private:
  struct Shared;
  void serveCommands();
  void serveClient(Socket* client);
  void serveReports();
  std::shared_ptr<Shared> shared_;
  std::thread command_thread_, report_thread_;
};

}  // namespace xarm
}  // namespace coder
