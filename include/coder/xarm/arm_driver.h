#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "coder/core/action.h"
#include "coder/xarm/client.h"
#include "coder/xarm/driver_config.h"
#include "coder/xarm/report_stream.h"

namespace coder {
namespace xarm {

/// What the driver knows about the arm.
struct ArmStatus {
  bool connected = false;            ///< the report stream is fresh
  std::array<double, 3> position{};  ///< [m] TCP in the base frame
  std::array<double, 7> joints{};    ///< [rad]
  double gripper_aperture = 0.0;     ///< [m] 0 = closed
  bool moving = false;
  bool stopped = false;    ///< after a stop, a fault or a lost connection, until clearError()
  int error_code = 0;      ///< controller error code, 0 = none
  std::string error_text;  ///< its name, or the driver's own fault ("connection lost ...")
};

struct StepOutcome {
  bool ok = false;
  std::string message;             ///< why, when not ok
  std::array<double, 3> target{};  ///< [m] the clamped target that was sent
  bool clamped = false;            ///< the box changed the target
  ArmStatus status;
};

/// Moves a real xArm one normalised action at a time, safely.
///
/// Every target is the current TCP plus the action times step_size, clamped
/// to the workspace box before it leaves the process; the controller's own
/// boundary and fence are set to the box plus a margin as a second guard.
/// A watchdog thread stops the arm when the report stream falls silent
/// (connection lost) or the arm moves while no step is running, and records
/// the fault; the arm then stays stopped until clearError(). ROS-free: the
/// xarm_driver node wires it to services and topics.
class ArmDriver {
 public:
  using Log = std::function<void(const std::string&)>;

  ArmDriver(DriverConfig config, Log log = nullptr);
  ~ArmDriver();
  ArmDriver(const ArmDriver&) = delete;
  ArmDriver& operator=(const ArmDriver&) = delete;

  /// Connects, waits for the report stream, pushes the boundary, runs the
  /// recovery sequence and enables the gripper.
  /// @throws ConnectionError / ControllerError saying what failed.
  void connect();

  /// One action. @throws InvalidInput for a NaN/inf or out-of-range action
  /// (nothing is sent). Other failures come back as ok = false.
  StepOutcome step(const core::Action& action);

  /// Moves to home with the gripper open.
  StepOutcome moveHome();

  /// Emergency stop: set state 4 repeated until the controller reports 4.
  /// @return true once confirmed; `message` says what happened.
  bool emergencyStop(std::string* message);

  /// Recovery: clean error, clean warning, motion enable, set mode 0, set
  /// state 0 (reconnecting first when needed). @return true when every stage
  /// succeeded and no error remains; `message` lists failed stages and codes.
  bool clearError(std::string* message);

  ArmStatus status() const;

  /// `p` clamped to the box. @return true when any coordinate changed.
  bool clampToBox(std::array<double, 3>* p) const;

  const DriverConfig& config() const { return config_; }

 private:
  StepOutcome moveTo(const std::array<double, 3>& target, bool clamped, int gripper_position);
  bool waitForMotion(const std::array<double, 3>& target,
                     std::chrono::steady_clock::time_point accepted, std::string* message);
  void waitForGripper(int target);
  std::array<double, 3> currentPosition();
  void fault(const std::string& text);
  void refreshError();
  void watchdog();
  void say(const std::string& text) const;

  DriverConfig config_;
  Log log_;
  Client client_;
  ReportStream reports_;
  std::atomic<bool> in_step_{false};
  std::atomic<bool> running_{false};
  std::thread watchdog_thread_;
  mutable std::mutex mutex_;
  // Held by clearError() and by the watchdog while it restores a lost
  // connection, so that a stop the watchdog sends cannot land after a clear.
  std::mutex recovery_mutex_;
  // Guarded by mutex_.
  bool stopped_ = false;
  bool connection_lost_ = false;
  int error_code_ = 0;
  std::string fault_text_;
  double gripper_aperture_ = 0.0;
  std::chrono::steady_clock::time_point cleared_at_{};  ///< end of the last successful recovery
};

}  // namespace xarm
}  // namespace coder
