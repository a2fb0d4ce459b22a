#include "coder/xarm/fake_controller.h"

#include <algorithm>
#include <cmath>

#include "coder/xarm/gripper_modbus.h"
#include "coder/xarm/realtime_report.h"

namespace coder {
namespace xarm {

namespace {
constexpr double kGripperRate = 1700.0;  // [units/s] full stroke in half a second
}

struct FakeController::Shared {
  std::unique_ptr<Listener> command_listener, report_listener;
  std::atomic<bool> running{true};
  std::atomic<int> drop_epoch{0};
  std::chrono::microseconds period{10000};
  std::atomic<std::int64_t> outage_until_ns{0};  // steady_clock; nothing is served before it

  bool inOutage() const {
    return std::chrono::steady_clock::now().time_since_epoch().count() < outage_until_ns.load();
  }
  mutable std::mutex mutex;
  // Guarded by mutex.
  Pose pose, target;
  float speed = 100.0F;  // [mm/s]
  ArmStateCode state = ArmStateCode::kReady;
  std::uint8_t mode = 0;
  int error = 0;
  int warning = 0;
  bool enabled = true;
  bool fence = false;
  bool reduced = false;
  Boundary boundary{1000, -1000, 1000, -1000, 1000, -1000};
  std::int32_t gripper = GripperModbus::kOpen;
  std::int32_t gripper_target = GripperModbus::kOpen;
  bool gripper_enabled = false;
  std::uint16_t gripper_speed = 1500;
  std::uint16_t command_count = 0;
  std::chrono::milliseconds stall{0};
  bool malformed_reply = false;
  bool malformed_report = false;
  std::uint64_t requests = 0, moves = 0;

  std::uint8_t statusLocked() const {
    std::uint8_t s = 0;
    if (error != 0) {
      s |= StatusBits::kError;
    }
    if (warning != 0) {
      s |= StatusBits::kWarning;
    }
    if (!enabled || state == ArmStateCode::kStopped || state == ArmStateCode::kNeedsStart) {
      s |= StatusBits::kCannotMove;
    }
    return s;
  }

  bool insideBoundary(const Pose& p) const {
    const auto& x = p.position_mm;
    return x[0] <= static_cast<float>(boundary.x_max) &&
           x[0] >= static_cast<float>(boundary.x_min) &&
           x[1] <= static_cast<float>(boundary.y_max) &&
           x[1] >= static_cast<float>(boundary.y_min) &&
           x[2] <= static_cast<float>(boundary.z_max) && x[2] >= static_cast<float>(boundary.z_min);
  }

  void tickLocked(double dt) {
    if (state == ArmStateCode::kMoving) {
      double dist2 = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double d = target.position_mm[i] - pose.position_mm[i];
        dist2 += d * d;
      }
      const double dist = std::sqrt(dist2);
      const double stride = speed * dt;
      if (dist <= stride) {
        pose = target;
        state = ArmStateCode::kReady;
      } else {
        for (int i = 0; i < 3; ++i) {
          pose.position_mm[i] +=
              static_cast<float>((target.position_mm[i] - pose.position_mm[i]) * stride / dist);
        }
      }
    }
    if (gripper_enabled && gripper != gripper_target) {
      const auto stride = static_cast<std::int32_t>(std::ceil(kGripperRate * dt));
      gripper += std::clamp(gripper_target - gripper, -stride, stride);
    }
  }

  std::vector<std::uint8_t> modbusLocked(const std::vector<std::uint8_t>& f) {
    auto exception = [&](std::uint8_t code) {
      return std::vector<std::uint8_t>{GripperModbus::kSlaveId,
                                       static_cast<std::uint8_t>((f.size() > 1 ? f[1] : 0) | 0x80U),
                                       code};
    };
    if (f.size() < 6 || f[0] != GripperModbus::kSlaveId) {
      return exception(0x03);
    }
    const auto address = static_cast<std::uint16_t>((f[2] << 8) | f[3]);
    const auto count = static_cast<std::uint16_t>((f[4] << 8) | f[5]);
    if (f[1] == GripperModbus::kWriteMultiple) {
      if (f.size() < 7U + 2U * count || f[6] != 2 * count) {
        return exception(0x03);
      }
      auto reg = [&](int i) {
        return static_cast<std::uint16_t>((f[7 + 2 * i] << 8) | f[8 + 2 * i]);
      };
      if (address == GripperModbus::kEnable && count == 1) {
        gripper_enabled = reg(0) != 0;
      } else if (address == GripperModbus::kMode && count == 1) {
        // Position mode is the only one the fake knows.
      } else if (address == GripperModbus::kSpeed && count == 1) {
        gripper_speed = reg(0);
      } else if (address == GripperModbus::kTargetPosition && count == 2) {
        const auto v =
            static_cast<std::int32_t>((static_cast<std::uint32_t>(reg(0)) << 16) | reg(1));
        gripper_target = std::clamp(v, GripperModbus::kClosed, GripperModbus::kOpen);
      } else {
        return exception(0x02);
      }
      return {f.begin(), f.begin() + 6};
    }
    if (f[1] == GripperModbus::kReadHolding) {
      std::vector<std::uint8_t> out{GripperModbus::kSlaveId, GripperModbus::kReadHolding,
                                    static_cast<std::uint8_t>(2 * count)};
      if (address == GripperModbus::kCurrentPosition && count == 2) {
        const auto u = static_cast<std::uint32_t>(gripper);
        out.insert(out.end(),
                   {static_cast<std::uint8_t>(u >> 24), static_cast<std::uint8_t>(u >> 16),
                    static_cast<std::uint8_t>(u >> 8), static_cast<std::uint8_t>(u)});
      } else if (address == GripperModbus::kError && count == 1) {
        out.insert(out.end(), {0, 0});
      } else {
        return exception(0x02);
      }
      return out;
    }
    return exception(0x01);
  }

  Response handleLocked(const Request& q) {
    ++requests;
    Response r;
    r.transaction_id = q.transaction_id;
    r.reg = q.reg;
    ParamReader in(q.params, "fake controller request");
    ParamWriter out;
    switch (static_cast<Register>(q.reg)) {
      case Register::kMotionEnable:
        in.u8();
        enabled = in.u8() != 0;
        if (!enabled) {
          state = ArmStateCode::kStopped;
          target = pose;
        }
        break;
      case Register::kSetState: {
        const std::uint8_t s = in.u8();
        if (s == static_cast<std::uint8_t>(StateCommand::kStop)) {
          state = ArmStateCode::kStopped;
          target = pose;
        } else if (s == static_cast<std::uint8_t>(StateCommand::kPause)) {
          state = ArmStateCode::kPaused;
        } else if (s == static_cast<std::uint8_t>(StateCommand::kStart) && error == 0 && enabled) {
          state = ArmStateCode::kReady;
          target = pose;
        }
        break;
      }
      case Register::kGetState:
        out.u8(static_cast<std::uint8_t>(state));
        break;
      case Register::kGetErrorWarning:
        out.u8(static_cast<std::uint8_t>(error)).u8(static_cast<std::uint8_t>(warning));
        break;
      case Register::kCleanError:
        error = 0;
        break;
      case Register::kCleanWarning:
        warning = 0;
        break;
      case Register::kSetMode:
        mode = in.u8();
        state = ArmStateCode::kNeedsStart;
        target = pose;
        break;
      case Register::kMoveLine: {
        Pose t;
        for (float& v : t.position_mm) {
          v = in.f32();
        }
        for (float& v : t.rpy_rad) {
          v = in.f32();
        }
        const float speed_cmd = in.f32();
        in.f32();
        in.f32();
        ++moves;
        if (error != 0 || !enabled || state == ArmStateCode::kStopped ||
            state == ArmStateCode::kNeedsStart || state == ArmStateCode::kPaused || mode != 0) {
          break;  // refused: the status byte says cannot move
        }
        if (fence && !insideBoundary(t)) {
          error = 35;
          state = ArmStateCode::kStopped;
          target = pose;
          break;
        }
        target = t;
        speed = std::max(1.0F, speed_cmd);
        state = ArmStateCode::kMoving;
        ++command_count;
        break;
      }
      case Register::kGetTcpPose:
        for (float v : pose.position_mm) {
          out.f32(v);
        }
        for (float v : pose.rpy_rad) {
          out.f32(v);
        }
        break;
      case Register::kGetJoints:
        for (int i = 0; i < 7; ++i) {
          out.f32(0.0F);
        }
        break;
      case Register::kReducedMode:
        reduced = in.u8() != 0;
        break;
      case Register::kWorkspaceBoundary:
        boundary.x_max = in.i32();
        boundary.x_min = in.i32();
        boundary.y_max = in.i32();
        boundary.y_min = in.i32();
        boundary.z_max = in.i32();
        boundary.z_min = in.i32();
        break;
      case Register::kFence:
        fence = in.u8() != 0;
        break;
      case Register::kToolModbus:
        r.params = modbusLocked(q.params);
        r.status = statusLocked();
        return r;
      default:
        r.status = StatusBits::kCannotMove;
        return r;
    }
    r.params = out.take();
    r.status = statusLocked();
    return r;
  }
};

FakeController::FakeController(FakeControllerOptions options)
    : shared_(std::make_shared<Shared>()) {
  shared_->command_listener = std::make_unique<Listener>(options.command_port);
  shared_->report_listener = std::make_unique<Listener>(options.report_port);
  shared_->pose = options.home;
  shared_->target = options.home;
  const double rate = options.report_rate > 0 ? options.report_rate : 100.0;
  shared_->period = std::chrono::microseconds(static_cast<std::int64_t>(1e6 / rate));
  command_thread_ = std::thread([this] { serveCommands(); });
  report_thread_ = std::thread([this] { serveReports(); });
}

FakeController::~FakeController() {
  shared_->running = false;
  command_thread_.join();
  report_thread_.join();
}

int FakeController::commandPort() const { return shared_->command_listener->port(); }
int FakeController::reportPort() const { return shared_->report_listener->port(); }

void FakeController::dropConnections(std::chrono::milliseconds outage) {
  shared_->outage_until_ns = (std::chrono::steady_clock::now() + outage).time_since_epoch().count();
  ++shared_->drop_epoch;
}

void FakeController::stallReplies(std::chrono::milliseconds delay) {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->stall = delay;
}

void FakeController::injectError(int code) {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->error = code;
  shared_->state = ArmStateCode::kStopped;
  shared_->target = shared_->pose;
}

void FakeController::sendMalformedReply() {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->malformed_reply = true;
}

void FakeController::sendMalformedReport() {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->malformed_report = true;
}

#define CODER_FAKE_GETTER(type, name, expr)           \
  type FakeController::name() const {                 \
    std::lock_guard<std::mutex> lock(shared_->mutex); \
    return shared_->expr;                             \
  }
CODER_FAKE_GETTER(Pose, pose, pose)
CODER_FAKE_GETTER(ArmStateCode, state, state)
CODER_FAKE_GETTER(int, errorCode, error)
CODER_FAKE_GETTER(std::int32_t, gripperPosition, gripper)
CODER_FAKE_GETTER(Boundary, boundary, boundary)
CODER_FAKE_GETTER(bool, fenceOn, fence)
CODER_FAKE_GETTER(bool, motionEnabled, enabled)
CODER_FAKE_GETTER(std::uint64_t, requests, requests)
CODER_FAKE_GETTER(std::uint64_t, moveCommands, moves)
#undef CODER_FAKE_GETTER

void FakeController::serveCommands() {
  Shared& sh = *shared_;
  std::vector<std::thread> sessions;
  while (sh.running) {
    if (sh.inOutage()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    Socket client = sh.command_listener->accept(std::chrono::milliseconds(20));
    if (client.isOpen()) {
      auto owned = std::make_shared<Socket>(std::move(client));
      sessions.emplace_back([this, owned] { serveClient(owned.get()); });
    }
  }
  for (std::thread& t : sessions) {
    t.join();
  }
}

void FakeController::serveClient(Socket* client) {
  Shared& sh = *shared_;
  const int epoch = sh.drop_epoch;
  std::vector<std::uint8_t> buffer;
  std::uint8_t chunk[2048];
  try {
    while (sh.running && sh.drop_epoch == epoch) {
      const std::size_t n =
          client->receiveSome(chunk, sizeof(chunk), std::chrono::milliseconds(10));
      buffer.insert(buffer.end(), chunk, chunk + n);
      Request q;
      std::size_t used = 0;
      while ((used = FrameCodec::decodeRequest(buffer.data(), buffer.size(), &q)) > 0) {
        buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used));
        Response r;
        std::chrono::milliseconds stall{0};
        bool malformed = false;
        {
          std::lock_guard<std::mutex> lock(sh.mutex);
          try {
            r = sh.handleLocked(q);
          } catch (const ProtocolError&) {
            r.transaction_id = q.transaction_id;
            r.reg = q.reg;
            r.status = StatusBits::kCannotMove;  // too few parameter bytes
          }
          stall = sh.stall;
          malformed = sh.malformed_reply;
          sh.malformed_reply = false;
        }
        if (stall.count() > 0) {
          std::this_thread::sleep_for(stall);
        }
        std::vector<std::uint8_t> frame = FrameCodec::encodeResponse(r);
        if (malformed) {
          frame[2] = 0x7F;  // protocol id 0x7F02
        }
        client->sendAll(frame.data(), frame.size(), std::chrono::milliseconds(500));
      }
    }
  } catch (const Error&) {
    // The client went away or sent garbage: its session ends.
  }
}

void FakeController::serveReports() {
  Shared& sh = *shared_;
  const auto period = sh.period;
  Socket client;
  int epoch = sh.drop_epoch;
  auto next = std::chrono::steady_clock::now();
  while (sh.running) {
    next += period;
    std::this_thread::sleep_until(next);
    RealtimeReport report;
    bool malformed = false;
    {
      std::lock_guard<std::mutex> lock(sh.mutex);
      sh.tickLocked(std::chrono::duration<double>(period).count());
      report.state = static_cast<std::uint8_t>(sh.state);
      report.mode = sh.mode;
      report.command_count = sh.command_count;
      report.pose = sh.pose;
      malformed = sh.malformed_report;
      sh.malformed_report = false;
    }
    if (sh.drop_epoch != epoch) {
      client.close();
      epoch = sh.drop_epoch;
    }
    if (sh.inOutage()) {
      continue;  // the arm keeps moving; nobody hears about it
    }
    if (!client.isOpen()) {
      client = sh.report_listener->accept(std::chrono::milliseconds(0));
      if (!client.isOpen()) {
        continue;
      }
    }
    std::vector<std::uint8_t> frame = report.encode();
    if (malformed) {
      frame[0] = 0xFF;
    }
    try {
      client.sendAll(frame.data(), frame.size(), std::chrono::milliseconds(50));
    } catch (const Error&) {
      client.close();
    }
  }
}

}  // namespace xarm
}  // namespace coder
