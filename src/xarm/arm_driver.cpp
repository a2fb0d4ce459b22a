#include "coder/xarm/arm_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "coder/xarm/commands.h"
#include "coder/xarm/controller_error.h"
#include "coder/xarm/gripper_modbus.h"

namespace coder {
namespace xarm {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

milliseconds ms(double seconds) {
  return milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
}

constexpr double kArrivalTolerance = 0.002;    // [m] a target this close counts as reached
constexpr int kGripperTolerance = 10;          // [gripper units]
constexpr milliseconds kStaleStopWindow{500};  // after a recovery, see the watchdog

ClientOptions clientOptions(const DriverConfig& c) {
  ClientOptions o;
  o.host = c.robot_ip;
  o.port = c.command_port;
  o.connect_timeout = ms(c.connect_timeout);
  o.reply_timeout = ms(c.reply_timeout);
  return o;
}

std::string stateName(int s) {
  switch (s) {
    case 1:
      return "moving";
    case 2:
      return "ready";
    case 3:
      return "paused";
    case 4:
      return "stopped";
    case 5:
      return "needs set state 0";
    default:
      return "state " + std::to_string(s);
  }
}

}  // namespace

ArmDriver::ArmDriver(DriverConfig config, Log log)
    : config_(std::move(config)),
      log_(std::move(log)),
      client_(clientOptions(config_), log_),
      reports_(config_.robot_ip, config_.report_port, log_) {
  config_.validate("xarm driver configuration");
}

ArmDriver::~ArmDriver() {
  running_ = false;
  if (watchdog_thread_.joinable()) {
    watchdog_thread_.join();
  }
  reports_.stop();
}

void ArmDriver::say(const std::string& text) const {
  if (log_) {
    log_(text);
  }
}

void ArmDriver::connect() {
  client_.connect();
  reports_.start();
  const auto deadline = Clock::now() + ms(std::max(1.0, 4 * config_.connect_timeout));
  while (reports_.frames() == 0) {
    if (Clock::now() > deadline) {
      throw ConnectionError("xarm: no real-time report from " + config_.robot_ip + ":" +
                            std::to_string(config_.report_port) + " within " +
                            std::to_string(4 * config_.connect_timeout) + " s");
    }
    std::this_thread::sleep_for(milliseconds(5));
  }
  if (config_.push_boundary) {
    const double m = config_.boundary_margin;
    Boundary b;
    auto mm = [](double v) { return static_cast<std::int32_t>(std::lround(v * 1000.0)); };
    b.x_max = mm(config_.box_max[0] + m);
    b.x_min = mm(config_.box_min[0] - m);
    b.y_max = mm(config_.box_max[1] + m);
    b.y_min = mm(config_.box_min[1] - m);
    b.z_max = mm(config_.box_max[2] + m);
    b.z_min = mm(config_.box_min[2] - m);
    client_.call(Commands::setBoundary(b));
    client_.call(Commands::setFence(true));
  }
  std::string message;
  if (!clearError(&message)) {
    throw ControllerError(error_code_, "the recovery sequence failed at connect: " + message);
  }
  GripperModbus::checkWriteReply(
      client_.call(Commands::toolModbus(GripperModbus::enable(true))).params);
  GripperModbus::checkWriteReply(
      client_.call(Commands::toolModbus(GripperModbus::setPositionMode())).params);
  GripperModbus::checkWriteReply(client_
                                     .call(Commands::toolModbus(GripperModbus::setSpeed(
                                         static_cast<std::uint16_t>(config_.gripper_speed))))
                                     .params);
  if (!running_.exchange(true)) {
    watchdog_thread_ = std::thread([this] { watchdog(); });
  }
  say("xarm: connected to " + config_.robot_ip + ", boundary " +
      (config_.push_boundary ? "set" : "not set"));
}

bool ArmDriver::clampToBox(std::array<double, 3>* p) const {
  bool changed = false;
  for (int i = 0; i < 3; ++i) {
    const double c = std::clamp((*p)[i], config_.box_min[i], config_.box_max[i]);
    changed = changed || c != (*p)[i];
    (*p)[i] = c;
  }
  return changed;
}

std::array<double, 3> ArmDriver::currentPosition() {
  RealtimeReport r;
  if (reports_.age() < ms(config_.watchdog_timeout) && reports_.latest(&r, nullptr)) {
    return {r.pose.position_mm[0] / 1000.0, r.pose.position_mm[1] / 1000.0,
            r.pose.position_mm[2] / 1000.0};
  }
  const Pose p = Commands::parsePose(client_.call(Commands::getTcpPose()));
  return {p.position_mm[0] / 1000.0, p.position_mm[1] / 1000.0, p.position_mm[2] / 1000.0};
}

StepOutcome ArmDriver::step(const core::Action& action) {
  action.validate();
  std::array<double, 3> target{};
  try {
    const auto now = currentPosition();
    const std::array<float, 3> d{action.dx, action.dy, action.dz};
    for (int i = 0; i < 3; ++i) {
      target[i] = now[i] + config_.step_size * d[i];
    }
  } catch (const Error& e) {
    StepOutcome out;
    out.message = std::string("cannot read the TCP pose: ") + e.what();
    out.status = status();
    return out;
  }
  const bool clamped = clampToBox(&target);
  const double open01 = (static_cast<double>(action.gripper) + 1.0) / 2.0;
  const int gripper = static_cast<int>(std::lround(
      config_.gripper_closed + open01 * (config_.gripper_open - config_.gripper_closed)));
  return moveTo(target, clamped, gripper);
}

StepOutcome ArmDriver::moveHome() {
  std::array<double, 3> target = config_.home;
  const bool clamped = clampToBox(&target);
  return moveTo(target, clamped, config_.gripper_open);
}

StepOutcome ArmDriver::moveTo(const std::array<double, 3>& target, bool clamped,
                              int gripper_position) {
  StepOutcome out;
  out.target = target;
  out.clamped = clamped;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (stopped_) {
      const std::string why = !fault_text_.empty() ? fault_text_
                              : error_code_ != 0   ? ControllerError::name(error_code_)
                                                   : std::string("emergency stop");
      out.message = "the arm is stopped (" + why + "); call xarm/clear_error";
      lock.unlock();
      out.status = status();
      return out;
    }
  }
  struct InStep {
    std::atomic<bool>& flag;
    explicit InStep(std::atomic<bool>& f) : flag(f) { flag = true; }
    ~InStep() { flag = false; }
  } in_step(in_step_);
  try {
    Pose pose;
    for (int i = 0; i < 3; ++i) {
      pose.position_mm[i] = static_cast<float>(target[i] * 1000.0);
      pose.rpy_rad[i] = static_cast<float>(config_.orientation[i]);
    }
    const Response reply =
        client_.call(Commands::moveLine(pose, static_cast<float>(config_.speed * 1000.0),
                                        static_cast<float>(config_.acceleration * 1000.0)));
    if ((reply.status & StatusBits::kError) != 0) {
      refreshError();
      std::lock_guard<std::mutex> lock(mutex_);
      stopped_ = true;
      out.message = ControllerError(error_code_, "move refused").what();
    } else if ((reply.status & StatusBits::kCannotMove) != 0) {
      RealtimeReport r;
      const int s = reports_.latest(&r, nullptr) ? r.state : 0;
      out.message = "xarm controller cannot move (" + stateName(s) + "); call xarm/clear_error";
    } else if (waitForMotion(target, Clock::now(), &out.message)) {
      const std::int32_t g = std::clamp<std::int32_t>(gripper_position, 0, 850);
      GripperModbus::checkWriteReply(
          client_.call(Commands::toolModbus(GripperModbus::setTarget(g))).params);
      waitForGripper(g);
      out.ok = true;
    }
  } catch (const ControllerError& e) {
    out.message = e.what();
  } catch (const ProtocolError& e) {
    say(std::string(e.what()) + "; the connection was reset and the step failed");
    out.message = e.what();
  } catch (const ConnectionError& e) {
    out.message = e.what();
  }
  out.status = status();
  return out;
}

bool ArmDriver::waitForMotion(const std::array<double, 3>& target,
                              std::chrono::steady_clock::time_point accepted,
                              std::string* message) {
  const auto deadline = Clock::now() + ms(config_.motion_timeout);
  bool seen_moving = false;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (connection_lost_ || stopped_) {
        *message = "the step was interrupted: " +
                   (fault_text_.empty() ? std::string("stopped") : fault_text_);
        return false;
      }
    }
    RealtimeReport r;
    Clock::time_point received;
    // Reports older than the controller's acceptance of the move describe
    // the arm before it.
    if (reports_.latest(&r, &received) && received > accepted) {
      double dist2 = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double d = r.pose.position_mm[i] / 1000.0 - target[i];
        dist2 += d * d;
      }
      const auto state = static_cast<ArmStateCode>(r.state);
      seen_moving = seen_moving || state == ArmStateCode::kMoving;
      if (state == ArmStateCode::kStopped) {
        refreshError();
        std::lock_guard<std::mutex> lock(mutex_);
        stopped_ = true;
        *message = error_code_ != 0 ? ControllerError(error_code_, "during the step").what()
                                    : std::string("the controller stopped the motion");
        return false;
      }
      if (state == ArmStateCode::kReady && (seen_moving || std::sqrt(dist2) < kArrivalTolerance)) {
        return true;
      }
    }
    if (Clock::now() > deadline) {
      std::string ignored;
      emergencyStop(&ignored);
      fault("a step did not finish within " + std::to_string(config_.motion_timeout) + " s");
      *message = "the step did not finish within " + std::to_string(config_.motion_timeout) +
                 " s; the arm was stopped";
      return false;
    }
    std::this_thread::sleep_for(milliseconds(5));
  }
}

void ArmDriver::waitForGripper(int target) {
  const auto deadline = Clock::now() + ms(config_.gripper_timeout);
  int last = -1;
  for (;;) {
    const int now = GripperModbus::parseRead(
        client_.call(Commands::toolModbus(GripperModbus::readPosition())).params, 2);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      gripper_aperture_ = config_.gripper_max_aperture * std::clamp(now, 0, 850) / 850.0;
    }
    // Done at the target, or when the fingers stopped (they close on an object).
    if (std::abs(now - target) <= kGripperTolerance || now == last || Clock::now() > deadline) {
      return;
    }
    last = now;
    std::this_thread::sleep_for(milliseconds(30));
  }
}

bool ArmDriver::emergencyStop(std::string* message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  for (int attempt = 1; attempt <= 50; ++attempt) {
    try {
      client_.call(Commands::setState(StateCommand::kStop));
      if (Commands::parseState(client_.call(Commands::getState())) == ArmStateCode::kStopped) {
        *message = "stopped (confirmed after " + std::to_string(attempt) + " request" +
                   (attempt > 1 ? "s" : "") + ")";
        say("xarm: emergency stop " + *message);
        return true;
      }
    } catch (const Error& e) {
      *message = e.what();
      try {
        client_.connect();
      } catch (const Error&) {
        // Keep repeating until the attempts run out.
      }
    }
    std::this_thread::sleep_for(milliseconds(20));
  }
  *message = "the controller did not confirm the stop: " + *message;
  say("xarm: " + *message);
  return false;
}

bool ArmDriver::clearError(std::string* message) {
  std::lock_guard<std::mutex> recovery(recovery_mutex_);
  std::string failed;
  auto stage = [&](const char* name, const Request& request) {
    try {
      client_.call(request);
    } catch (const Error& e) {
      failed += std::string(failed.empty() ? "" : "; ") + name + ": " + e.what();
    }
  };
  try {
    client_.connect();
  } catch (const Error& e) {
    *message = std::string("cannot reach the controller: ") + e.what();
    return false;
  }
  reports_.start();
  stage("clean error", Commands::cleanError());
  stage("clean warning", Commands::cleanWarning());
  stage("motion enable", Commands::motionEnable(true));
  stage("set mode 0", Commands::setMode(Mode::kPosition));
  stage("set state 0", Commands::setState(StateCommand::kStart));
  // Recovered means observable again: wait for a fresh report.
  const auto deadline = Clock::now() + ms(std::max(1.0, 2 * config_.connect_timeout));
  while (reports_.age() > ms(config_.watchdog_timeout) && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  if (reports_.age() > ms(config_.watchdog_timeout)) {
    failed += std::string(failed.empty() ? "" : "; ") + "no real-time report from " +
              config_.robot_ip + ":" + std::to_string(config_.report_port);
  }
  int error = 0;
  int state = 0;
  try {
    error = Commands::parseErrorWarning(client_.call(Commands::getErrorWarning()))[0];
    state = static_cast<int>(Commands::parseState(client_.call(Commands::getState())));
  } catch (const Error& e) {
    failed += std::string(failed.empty() ? "" : "; ") + "read back: " + e.what();
  }
  if (error != 0) {
    failed +=
        std::string(failed.empty() ? "" : "; ") + ControllerError(error, "still present").what();
  } else if (failed.empty() && state != static_cast<int>(ArmStateCode::kReady) &&
             state != static_cast<int>(ArmStateCode::kMoving)) {
    failed = "the controller reports " + stateName(state) + " after set state 0";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  error_code_ = error;
  if (!failed.empty()) {
    *message = failed;
    return false;
  }
  stopped_ = false;
  connection_lost_ = false;
  fault_text_.clear();
  cleared_at_ = Clock::now();
  *message = "recovered: error cleaned, motion enabled, position mode, ready";
  return true;
}

void ArmDriver::refreshError() {
  try {
    const int code = Commands::parseErrorWarning(client_.call(Commands::getErrorWarning()))[0];
    std::lock_guard<std::mutex> lock(mutex_);
    error_code_ = code;
  } catch (const Error& e) {
    say(std::string("xarm: cannot read the error code: ") + e.what());
  }
}

void ArmDriver::fault(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
  if (fault_text_ != text) {
    fault_text_ = text;
    say("xarm: " + text);
  }
}

ArmStatus ArmDriver::status() const {
  ArmStatus s;
  RealtimeReport r;
  if (reports_.latest(&r, nullptr)) {
    for (int i = 0; i < 3; ++i) {
      s.position[i] = r.pose.position_mm[i] / 1000.0;
    }
    std::copy(r.joints_rad.begin(), r.joints_rad.end(), s.joints.begin());
    s.moving = r.state == static_cast<std::uint8_t>(ArmStateCode::kMoving);
  }
  s.connected = reports_.age() < ms(config_.watchdog_timeout);
  std::lock_guard<std::mutex> lock(mutex_);
  s.gripper_aperture = gripper_aperture_;
  s.stopped = stopped_;
  s.error_code = error_code_;
  if (!fault_text_.empty()) {
    s.error_text = fault_text_;
  } else if (error_code_ != 0) {
    s.error_text = ControllerError::name(error_code_);
  }
  return s;
}

void ArmDriver::watchdog() {
  const auto silence = ms(config_.watchdog_timeout);
  auto moving_since = Clock::time_point{};
  auto next_reconnect = Clock::now();
  int last_state = 0;
  Clock::time_point seen_clear{};
  bool ready_since_clear = true;
  while (running_) {
    std::this_thread::sleep_for(milliseconds(5));
    const auto now = Clock::now();
    bool lost = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lost = connection_lost_;
    }
    if (!lost && reports_.age() > silence) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        connection_lost_ = true;
      }
      fault("connection lost: no report for " + std::to_string(reports_.age().count()) + " ms");
      client_.disconnect();
      next_reconnect = now;
      continue;
    }
    if (lost) {
      // Reconnect and make sure the arm is stopped before anything else.
      // The connection counts as back once the stop went through and the
      // reports flow again; until then the stop is repeated.
      if (now >= next_reconnect) {
        std::lock_guard<std::mutex> recovery(recovery_mutex_);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (!connection_lost_) {
            continue;  // a clearError() meanwhile restored the connection
          }
        }
        try {
          client_.call(Commands::setState(StateCommand::kStop));
          if (reports_.age() <= silence) {
            say("xarm: reconnected; the arm was stopped; call xarm/clear_error to resume");
            std::lock_guard<std::mutex> lock(mutex_);
            connection_lost_ = false;
          } else {
            next_reconnect = now + milliseconds(50);
          }
        } catch (const Error&) {
          next_reconnect = now + milliseconds(200);
        }
      }
      continue;
    }
    RealtimeReport r;
    Clock::time_point received;
    if (!reports_.latest(&r, &received)) {
      continue;
    }
    {
      // Frames from before the last recovery describe the old fault, and so
      // may the stopped frames that were already on their way when it
      // finished: until the controller reports a state other than stopped
      // (for at most kStaleStopWindow), a stopped frame is not a new stop.
      std::lock_guard<std::mutex> lock(mutex_);
      if (received <= cleared_at_) {
        continue;
      }
      if (cleared_at_ != seen_clear) {
        seen_clear = cleared_at_;
        ready_since_clear = false;
      }
      const bool stopped = r.state == static_cast<std::uint8_t>(ArmStateCode::kStopped);
      if (!stopped) {
        ready_since_clear = true;
      } else if (!ready_since_clear && received < cleared_at_ + kStaleStopWindow) {
        continue;
      }
    }
    if (r.state == static_cast<std::uint8_t>(ArmStateCode::kStopped) && last_state != r.state) {
      refreshError();
      std::lock_guard<std::mutex> lock(mutex_);
      stopped_ = true;
    }
    last_state = r.state;
    if (r.state == static_cast<std::uint8_t>(ArmStateCode::kMoving) && !in_step_) {
      if (moving_since == Clock::time_point{}) {
        moving_since = now;
      } else if (now - moving_since > silence) {
        std::string message;
        emergencyStop(&message);
        fault("the arm moved while no step was running; stopped");
        moving_since = Clock::time_point{};
      }
    } else {
      moving_since = Clock::time_point{};
    }
  }
}

}  // namespace xarm
}  // namespace coder
