#include <algorithm>
#include <cmath>
#include <sstream>

#include "coder/core/error.h"
#include "coder/sim/mujoco_model.h"
#include "coder/sim/task.h"

namespace coder {
namespace sim {

namespace {

using Vec3 = std::array<double, 3>;

constexpr double kBlockHalf = 0.02;  // [m] the block is a 4 cm cube
constexpr float kOpen = 1.0F;
constexpr float kClosed = -1.0F;

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double distanceXy(const Vec3& a, const Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// Proportional move toward `target`, one full action per step size.
core::Action toward(const ArmReadout& arm, const Vec3& target, float gripper) {
  auto axis = [&](int i) {
    return static_cast<float>(std::clamp((target[i] - arm.tcp[i]) / arm.step_size, -1.0, 1.0));
  };
  return {axis(0), axis(1), axis(2), gripper};
}

Vec3 bodyPosition(const mjData* d, int body) {
  const mjtNum* p = d->xpos + xyzOffset(body);
  return {p[0], p[1], p[2]};
}

int requireBody(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  if (id < 0) {
    throw SimError(std::string("task scene has no body '") + name + "'");
  }
  return id;
}

int requireJoint(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  if (id < 0) {
    throw SimError(std::string("task scene has no joint '") + name + "'");
  }
  return id;
}

// Places a free body at (x, y, z), upright and at rest.
void placeFree(const mjModel* m, mjData* d, int body, double x, double y, double z) {
  const int qpos = m->jnt_qposadr[m->body_jntadr[body]];
  const int qvel = m->jnt_dofadr[m->body_jntadr[body]];
  const double pose[7] = {x, y, z, 1, 0, 0, 0};
  std::copy(pose, pose + 7, d->qpos + qpos);
  std::fill(d->qvel + qvel, d->qvel + qvel + 6, 0.0);
}

std::string blockXml() {
  std::ostringstream out;
  out << "    <body name=\"block\" pos=\"0.4 0 " << kBlockHalf << "\">\n"
      << "      <freejoint name=\"block_joint\"/>\n"
      << "      <geom name=\"block\" type=\"box\" size=\"" << kBlockHalf << " " << kBlockHalf << " "
      << kBlockHalf << "\" mass=\"0.05\" rgba=\"0.85 0.1 0.1 1\" friction=\"1.5 0.01 "
      << "0.001\" condim=\"4\" " << kRigidContact << "/>\n"
      << "    </body>\n";
  return out.str();
}

// Pick-and-lift shared by pickup and move: approach above, descend, close,
// hold still for `hold_steps` steps with the gripper closed, lift. The fingers
// close on the block within the step that closes them.
class GraspScript {
 public:
  explicit GraspScript(int hold_steps) : hold_steps_(hold_steps) {}

  void reset() {
    phase_ = 0;
    closed_steps_ = 0;
  }

  // Returns the action, or nothing once the block is held at `carry_z`.
  core::Action step(const ArmReadout& arm, const Vec3& block, const Vec3& carry_to) {
    const Vec3 above{block[0], block[1], block[2] + 0.07};
    const Vec3 grasp{block[0], block[1], block[2]};
    switch (phase_) {
      case 0:
        if (distanceXy(arm.tcp, above) < 0.01 && arm.tcp[2] > block[2] + 0.03) {
          phase_ = 1;
        }
        return toward(arm,
                      distanceXy(arm.tcp, above) < 0.03
                          ? above
                          : Vec3{above[0], above[1], std::max(arm.tcp[2], above[2])},
                      kOpen);
      case 1:
        if (std::abs(arm.tcp[2] - grasp[2]) < 0.008) {
          phase_ = 2;
        }
        if (distanceXy(arm.tcp, grasp) > 0.02) {
          phase_ = 0;
        }
        return toward(arm, grasp, kOpen);
      case 2:
        if (++closed_steps_ > hold_steps_) {
          phase_ = 3;
        }
        return toward(arm, grasp, kClosed);
      default:
        return toward(arm, carry_to, kClosed);
    }
  }

 private:
  int hold_steps_;
  int phase_ = 0;
  int closed_steps_ = 0;
};

class ReachTask : public Task {
 public:
  using Task::Task;
  std::string name() const override { return "reach"; }
  std::string sceneXml() const override { return blockXml(); }
  void bind(const mjModel* m) override { block_ = requireBody(m, "block"); }
  void reset(mjModel* m, mjData* d, std::mt19937_64* rng) override {
    placeFree(m, d, block_, uniform(rng, config().object_x), uniform(rng, config().object_y),
              kBlockHalf);
  }
  bool success(const mjModel*, const mjData* d, const ArmReadout& arm) const override {
    Vec3 top = bodyPosition(d, block_);
    top[2] += kBlockHalf;
    return distance(arm.tcp, top) < config().threshold;
  }
  core::Action expert(const mjModel*, const mjData* d, const ArmReadout& arm) override {
    const Vec3 b = bodyPosition(d, block_);
    const Vec3 top{b[0], b[1], b[2] + kBlockHalf};
    if (distanceXy(arm.tcp, top) > 0.02) {
      return toward(arm, {top[0], top[1], std::max(arm.tcp[2], top[2] + 0.04)}, kClosed);
    }
    return toward(arm, top, kClosed);
  }
  Vec3 goal(const mjModel*, const mjData* d) const override { return bodyPosition(d, block_); }

 private:
  int block_ = -1;
};

class PickupTask : public Task {
 public:
  using Task::Task;
  std::string name() const override { return "pickup"; }
  bool hasScriptedGrasp() const override { return true; }
  std::string sceneXml() const override { return blockXml(); }
  void bind(const mjModel* m) override { block_ = requireBody(m, "block"); }
  void reset(mjModel* m, mjData* d, std::mt19937_64* rng) override {
    placeFree(m, d, block_, uniform(rng, config().object_x), uniform(rng, config().object_y),
              kBlockHalf);
    script_.reset();
  }
  bool success(const mjModel*, const mjData* d, const ArmReadout&) const override {
    return bodyPosition(d, block_)[2] > kBlockHalf + config().threshold;
  }
  core::Action expert(const mjModel*, const mjData* d, const ArmReadout& arm) override {
    const Vec3 b = bodyPosition(d, block_);
    return script_.step(arm, b, {b[0], b[1], 0.15});
  }
  Vec3 goal(const mjModel*, const mjData* d) const override { return bodyPosition(d, block_); }

 private:
  int block_ = -1;
  GraspScript script_{config().grasp_hold_steps};
};

class MoveTask : public Task {
 public:
  using Task::Task;
  std::string name() const override { return "move"; }
  bool hasScriptedGrasp() const override { return true; }
  std::string sceneXml() const override {
    return blockXml() +
           "    <body name=\"goal\" pos=\"0.4 0.1 0.0025\">\n"
           "      <geom name=\"goal\" type=\"cylinder\" size=\"0.035 0.0005\" contype=\"0\" "
           "conaffinity=\"0\" rgba=\"0.1 0.75 0.2 1\"/>\n"
           "    </body>\n";
  }
  void bind(const mjModel* m) override {
    block_ = requireBody(m, "block");
    goal_ = requireBody(m, "goal");
  }
  void reset(mjModel* m, mjData* d, std::mt19937_64* rng) override {
    const double bx = uniform(rng, config().object_x);
    const double by = uniform(rng, config().object_y);
    double gx = bx;
    double gy = by;
    // The goal is at least 10 cm from the block, so that it must be carried.
    for (int i = 0; i < 100 && std::hypot(gx - bx, gy - by) < 0.1; ++i) {
      gx = uniform(rng, config().goal_x);
      gy = uniform(rng, config().goal_y);
    }
    m->body_pos[xyzOffset(goal_)] = gx;
    m->body_pos[xyzOffset(goal_) + 1] = gy;
    placeFree(m, d, block_, bx, by, kBlockHalf);
    script_.reset();
  }
  bool success(const mjModel*, const mjData* d, const ArmReadout&) const override {
    return distanceXy(bodyPosition(d, block_), bodyPosition(d, goal_)) < config().threshold;
  }
  core::Action expert(const mjModel*, const mjData* d, const ArmReadout& arm) override {
    const Vec3 g = bodyPosition(d, goal_);
    return script_.step(arm, bodyPosition(d, block_), {g[0], g[1], 0.06});
  }
  Vec3 goal(const mjModel*, const mjData* d) const override { return bodyPosition(d, goal_); }

 private:
  int block_ = -1;
  int goal_ = -1;
  GraspScript script_{config().grasp_hold_steps};
};

// A soft plush object approximated by four hinged segments (20 cm long).
class PullTask : public Task {
 public:
  using Task::Task;
  std::string name() const override { return "pull"; }
  std::string sceneXml() const override {
    std::ostringstream out;
    out << "    <body name=\"plush\" pos=\"0.45 0 0.015\">\n"
        << "      <freejoint name=\"plush_joint\"/>\n";
    std::string close;
    for (int i = 0; i < kSegments; ++i) {
      if (i > 0) {
        out << "      <body name=\"plush" << i << "\" pos=\"0.05 0 0\">\n"
            << "        <joint name=\"plush_bend" << i << "\" type=\"hinge\" axis=\"0 1 0\" "
            << "range=\"-0.8 0.8\" limited=\"true\" damping=\"0.02\" stiffness=\"0.05\"/>\n"
            << "        <joint name=\"plush_twist" << i << "\" type=\"hinge\" axis=\"0 0 1\" "
            << "range=\"-0.6 0.6\" limited=\"true\" damping=\"0.02\" stiffness=\"0.05\"/>\n";
        close += "      </body>\n";
      }
      out << "      <geom name=\"plush_geom" << i << "\" type=\"box\" size=\"0.024 0.026 0.015\""
          << " mass=\"0.03\" rgba=\"0.2 0.35 0.9 1\" friction=\"1.5 0.01 0.001\" condim=\"4\""
          << "/>\n";
    }
    out << close << "    </body>\n";
    return out.str();
  }
  void bind(const mjModel* m) override {
    root_ = requireBody(m, "plush");
    for (int i = 1; i < kSegments; ++i) {
      bends_.push_back(requireJoint(m, ("plush_bend" + std::to_string(i)).c_str()));
      bends_.push_back(requireJoint(m, ("plush_twist" + std::to_string(i)).c_str()));
    }
    last_ = requireBody(m, ("plush" + std::to_string(kSegments - 1)).c_str());
  }
  void reset(mjModel* m, mjData* d, std::mt19937_64* rng) override {
    // object_x is the near end; the object lies along +x, away from the robot.
    const double near_x = uniform(rng, config().object_x);
    placeFree(m, d, root_, near_x, uniform(rng, config().object_y), 0.015);
    start_x_ = near_x + 0.05 * (kSegments - 1) / 2.0;
    for (int j : bends_) {
      d->qpos[m->jnt_qposadr[j]] = 0.0;
      d->qvel[m->jnt_dofadr[j]] = 0.0;
    }
    phase_ = 0;
    closed_steps_ = 0;
  }
  bool success(const mjModel* m, const mjData* d, const ArmReadout&) const override {
    return start_x_ - centre(m, d) > config().threshold;
  }
  core::Action expert(const mjModel*, const mjData* d, const ArmReadout& arm) override {
    // Grasp the far segment and drag the whole object toward the robot.
    const Vec3 far = bodyPosition(d, last_);
    const Vec3 above{far[0], far[1], 0.08};
    const Vec3 grasp{far[0], far[1], 0.012};
    switch (phase_) {
      case 0:
        if (distanceXy(arm.tcp, above) < 0.01) {
          phase_ = 1;
        }
        return toward(arm, above, kOpen);
      case 1:
        if (arm.tcp[2] < grasp[2] + 0.006) {
          phase_ = 2;
        }
        return toward(arm, grasp, kOpen);
      case 2:
        if (++closed_steps_ >= 4) {
          phase_ = 3;
        }
        return toward(arm, grasp, kClosed);
      default:
        return toward(arm, {arm.tcp[0] - 0.05, arm.tcp[1], 0.04}, kClosed);
    }
  }
  Vec3 goal(const mjModel* m, const mjData* d) const override {
    return {centre(m, d) - config().threshold, bodyPosition(d, root_)[1], 0.0};
  }

 private:
  static constexpr int kSegments = 4;
  double centre(const mjModel* m, const mjData* d) const {
    double x = 0.0;
    for (int b = root_; b <= last_; ++b) {
      x += d->xipos[xyzOffset(b)];
    }
    (void)m;
    return x / (last_ - root_ + 1);
  }
  int root_ = -1;
  int last_ = -1;
  std::vector<int> bends_;
  double start_x_ = 0.0;  // [m] centre when placed
  int phase_ = 0;
  int closed_steps_ = 0;
};

// A rocker light switch: a lever on a hinge, leaning away from the robot when
// off; pushing its top toward the robot past centre turns it on.
class SwitchTask : public Task {
 public:
  using Task::Task;
  std::string name() const override { return "switch"; }
  std::string sceneXml() const override {
    return "    <body name=\"switch_base\" pos=\"0.45 0 0.02\">\n"
           "      <geom name=\"switch_base\" type=\"box\" size=\"0.04 0.05 0.02\" "
           "rgba=\"0.95 0.95 0.8 1\"/>\n"
           "      <body name=\"switch_lever\" pos=\"0 0 0.02\">\n"
           "        <joint name=\"switch_hinge\" type=\"hinge\" axis=\"0 1 0\" range=\"-0.6 0.6\" "
           "limited=\"true\" damping=\"0.05\" frictionloss=\"0.02\"/>\n"
           "        <geom name=\"switch_lever\" type=\"box\" pos=\"0 0 0.043\" "
           "size=\"0.008 0.03 0.028\" mass=\"0.05\" rgba=\"0.95 0.6 0.1 1\"/>\n"
           "      </body>\n"
           "    </body>\n";
  }
  void bind(const mjModel* m) override {
    base_ = requireBody(m, "switch_base");
    hinge_ = requireJoint(m, "switch_hinge");
  }
  void reset(mjModel* m, mjData* d, std::mt19937_64* rng) override {
    m->body_pos[xyzOffset(base_)] = uniform(rng, config().object_x);
    m->body_pos[xyzOffset(base_) + 1] = uniform(rng, config().object_y);
    d->qpos[m->jnt_qposadr[hinge_]] = 0.5;  // off: leaning away (+x)
    d->qvel[m->jnt_dofadr[hinge_]] = 0.0;
    phase_ = 0;
  }
  bool success(const mjModel* m, const mjData* d, const ArmReadout&) const override {
    return d->qpos[m->jnt_qposadr[hinge_]] < -config().threshold;
  }
  core::Action expert(const mjModel* m, const mjData* d, const ArmReadout& arm) override {
    const Vec3 base = bodyPosition(d, base_);
    const double angle = d->qpos[m->jnt_qposadr[hinge_]];
    // Lever top, 7 cm from the hinge at the top of the base.
    const Vec3 top{base[0] + 0.07 * std::sin(angle), base[1],
                   base[2] + 0.02 + 0.07 * std::cos(angle)};
    const Vec3 behind_high{top[0] + 0.035, top[1], top[2] + 0.06};
    const Vec3 behind{top[0] + 0.035, top[1], top[2] - 0.02};
    switch (phase_) {
      case 0:
        if (distance(arm.tcp, behind_high) < 0.01) {
          phase_ = 1;
        }
        return toward(arm, behind_high, kClosed);
      case 1:
        if (distance(arm.tcp, behind) < 0.008) {
          phase_ = 2;
        }
        return toward(arm, behind, kClosed);
      default: {
        // Slowly, so that the thin lever is pushed rather than jumped over.
        core::Action push = toward(arm, {arm.tcp[0] - 0.05, arm.tcp[1], behind[2]}, kClosed);
        push.dx = -0.4F;
        return push;
      }
    }
  }
  Vec3 goal(const mjModel*, const mjData* d) const override { return bodyPosition(d, base_); }

 private:
  int base_ = -1;
  int hinge_ = -1;
  int phase_ = 0;
};

// An open-top drawer on a slide inside a fixed cabinet; it opens toward the
// robot (-x).
class DrawerTask : public Task {
 public:
  using Task::Task;
  std::string name() const override { return "drawer"; }
  std::string sceneXml() const override {
    return "    <body name=\"cabinet\" pos=\"0.47 0 0\">\n"
           "      <geom type=\"box\" pos=\"0 0 0.003\" size=\"0.07 0.075 0.003\" "
           "rgba=\"0.45 0.3 0.2 1\"/>\n"
           "      <geom type=\"box\" pos=\"0 0.072 0.03\" size=\"0.07 0.003 0.03\" "
           "rgba=\"0.45 0.3 0.2 1\"/>\n"
           "      <geom type=\"box\" pos=\"0 -0.072 0.03\" size=\"0.07 0.003 0.03\" "
           "rgba=\"0.45 0.3 0.2 1\"/>\n"
           "      <geom type=\"box\" pos=\"0.067 0 0.03\" size=\"0.003 0.075 0.03\" "
           "rgba=\"0.45 0.3 0.2 1\"/>\n"
           "      <body name=\"drawer\" pos=\"0 0 0.008\">\n"
           "        <joint name=\"drawer_slide\" type=\"slide\" axis=\"1 0 0\" range=\"-0.14 0\" "
           "limited=\"true\" damping=\"2\" frictionloss=\"0.1\"/>\n"
           "        <geom type=\"box\" pos=\"0 0 0.002\" size=\"0.06 0.066 0.002\" mass=\"0.1\" "
           "rgba=\"0.9 0.75 0.45 1\"/>\n"
           "        <geom name=\"drawer_front\" type=\"box\" pos=\"-0.06 0 0.022\" "
           "size=\"0.004 0.066 0.022\" mass=\"0.05\" rgba=\"0.95 0.8 0.2 1\"/>\n"
           "        <geom type=\"box\" pos=\"0.057 0 0.018\" size=\"0.003 0.066 0.018\" "
           "mass=\"0.03\" rgba=\"0.9 0.75 0.45 1\"/>\n"
           "        <geom type=\"box\" pos=\"0 0.063 0.018\" size=\"0.06 0.003 0.018\" "
           "mass=\"0.03\" rgba=\"0.9 0.75 0.45 1\"/>\n"
           "        <geom type=\"box\" pos=\"0 -0.063 0.018\" size=\"0.06 0.003 0.018\" "
           "mass=\"0.03\" rgba=\"0.9 0.75 0.45 1\"/>\n"
           "      </body>\n"
           "    </body>\n";
  }
  void bind(const mjModel* m) override {
    cabinet_ = requireBody(m, "cabinet");
    drawer_ = requireBody(m, "drawer");
    slide_ = requireJoint(m, "drawer_slide");
  }
  void reset(mjModel* m, mjData* d, std::mt19937_64* rng) override {
    m->body_pos[xyzOffset(cabinet_)] = uniform(rng, config().object_x);
    m->body_pos[xyzOffset(cabinet_) + 1] = uniform(rng, config().object_y);
    d->qpos[m->jnt_qposadr[slide_]] = 0.0;
    d->qvel[m->jnt_dofadr[slide_]] = 0.0;
    phase_ = 0;
  }
  bool success(const mjModel* m, const mjData* d, const ArmReadout&) const override {
    return -d->qpos[m->jnt_qposadr[slide_]] > config().threshold;
  }
  core::Action expert(const mjModel*, const mjData* d, const ArmReadout& arm) override {
    const Vec3 drawer = bodyPosition(d, drawer_);
    // Fingers go down inside the drawer just behind its front wall, then pull.
    const Vec3 above{drawer[0] - 0.03, drawer[1], 0.1};
    const Vec3 inside{drawer[0] - 0.03, drawer[1], 0.025};
    switch (phase_) {
      case 0:
        if (distanceXy(arm.tcp, above) < 0.008) {
          phase_ = 1;
        }
        return toward(arm, {above[0], above[1], std::max(arm.tcp[2], 0.09)}, kClosed);
      case 1:
        if (arm.tcp[2] < inside[2] + 0.006) {
          phase_ = 2;
        }
        return toward(arm, inside, kClosed);
      default:
        return toward(arm, {arm.tcp[0] - 0.05, drawer[1], inside[2]}, kClosed);
    }
  }
  Vec3 goal(const mjModel*, const mjData* d) const override { return bodyPosition(d, drawer_); }

 private:
  int cabinet_ = -1;
  int drawer_ = -1;
  int slide_ = -1;
  int phase_ = 0;
};

}  // namespace

const std::vector<std::string>& Task::names() {
  static const std::vector<std::string> kNames = {"reach", "pickup", "move",
                                                  "pull",  "switch", "drawer"};
  return kNames;
}

std::unique_ptr<Task> Task::make(const std::string& name, const TaskConfig& config) {
  if (name == "reach") {
    return std::make_unique<ReachTask>(config);
  }
  if (name == "pickup") {
    return std::make_unique<PickupTask>(config);
  }
  if (name == "move") {
    return std::make_unique<MoveTask>(config);
  }
  if (name == "pull") {
    return std::make_unique<PullTask>(config);
  }
  if (name == "switch") {
    return std::make_unique<SwitchTask>(config);
  }
  if (name == "drawer") {
    return std::make_unique<DrawerTask>(config);
  }
  std::string valid;
  for (const auto& n : names()) {
    valid += (valid.empty() ? "" : ", ") + n;
  }
  throw InvalidInput("unknown task '" + name + "'; valid tasks: " + valid);
}

}  // namespace sim
}  // namespace coder
