#include "coder/sim/xarm_sim.h"

#include <algorithm>
#include <sstream>

#include "coder/core/error.h"
#include "coder/sim/urdf_mjcf.h"

namespace coder {
namespace sim {

namespace {

// A reachable configuration with the tool pointing down; the mocap weld pulls
// the arm from here to the home TCP position once, at construction.
const double kHomeGuess[6] = {0.0, -0.5, -0.8, 0.0, 1.3, 0.0};

std::string resolve(const std::string& root, const std::string& path) {
  return !path.empty() && path[0] == '/' ? path : root + "/" + path;
}

std::string buildScene(const SimConfig& c, const UrdfMjcf& robot, const Task& task) {
  std::ostringstream x;
  x.precision(9);
  const double tray_x = 0.5 * (c.box_min[0] + c.box_max[0]);
  const double tray_y = 0.5 * (c.box_min[1] + c.box_max[1]);
  const double half_x = 0.5 * (c.box_max[0] - c.box_min[0]) + 0.02;
  const double half_y = 0.5 * (c.box_max[1] - c.box_min[1]) + 0.02;
  x << "<mujoco model=\"coder_xarm_" << task.name() << "\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << c.timestep << "\" cone=\"elliptic\" impratio=\"5\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << 2 * c.image_size << "\" offheight=\"" << c.image_size
    << "\"/>\n"
    // Coarse tessellation: llvmpipe's cost is mostly per vertex, and MuJoCo's
    // defaults (28 slices, 16 stacks, 4x4 quads a box face) cost 2.7x more
    // render time for changes only along silhouette edges at 100x100.
    << "    <quality shadowsize=\"" << (c.shadows ? 1024 : 0) << "\" offsamples=\"0\" "
    << "numslices=\"16\" numstacks=\"2\" numquads=\"1\"/>\n"
    << "    <headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
    << "  </visual>\n"
    // The revision travels in the model, so that a tool linked against this
    // library at run time can tell which scene it builds.
    << "  <custom>\n    <numeric name=\"" << kSceneRevisionNumeric << "\" data=\"" << kSceneRevision
    << "\"/>\n  </custom>\n"
    << "  <default>\n"
    << "    <default class=\"visual\"><geom contype=\"0\" conaffinity=\"0\" "
       "group=\"1\"/></default>\n"
    << "    <default class=\"collision\"><geom contype=\"1\" conaffinity=\"1\" group=\"3\" "
    << "friction=\"1.5 0.01 0.001\" condim=\"4\" rgba=\"0.5 0.5 0.5 1\"/></default>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0.3 0.3 1.5\" dir=\"-0.2 -0.2 -1\" "
    << "diffuse=\"0.45 0.45 0.45\" specular=\"0 0 0\" castshadow=\""
    << (c.shadows ? "true" : "false")
    << "\"/>\n"
    // The table is drawn as a 4 cm slab but collides as the plane of its top
    // (unbounded; nothing reaches the slab's edges, 30 cm beyond the tray):
    // MuJoCo 2.2's box-box collider, given a box resting flat on another at
    // near-zero penetration and turned about the vertical, now and then
    // returns a phantom contact as deep as the box is wide, and the block
    // left lying on the table flew off at several m/s.
    << "    <geom name=\"table_top\" type=\"box\" pos=\"0.3 0 -0.02\" size=\"0.55 0.6 0.02\" "
    << "contype=\"0\" conaffinity=\"0\" rgba=\"0.45 0.42 0.4 1\"/>\n"
    << "    <geom name=\"table\" type=\"plane\" pos=\"0.3 0 0\" size=\"0.55 0.6 0.05\" group=\"3\" "
    << kRigidContact << " rgba=\"0.45 0.42 0.4 1\"/>\n"
    << "    <geom name=\"tray\" type=\"box\" pos=\"" << tray_x << " " << tray_y
    << " 0.001\" size=\"" << half_x << " " << half_y
    << " 0.001\" rgba=\"0.62 0.66 0.7 1\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "    <body name=\"mocap\" mocap=\"true\" pos=\"" << c.home[0] << " " << c.home[1] << " "
    << c.home[2] << "\" quat=\"0 1 0 0\"/>\n"
    << robot.bodies() << task.sceneXml()
    << "  </worldbody>\n"
    // The joint limit closes the gripper; finger-finger contacts would only
    // let fast-closing fingers tunnel through each other.
    << "  <contact>\n    <exclude body1=\"left_finger\" body2=\"right_finger\"/>\n  </contact>\n"
    << "  <equality>\n"
    << "    <weld body1=\"mocap\" body2=\"link_tcp\" relpose=\"0 0 0 1 0 0 0\" "
    << "solref=\"0.02 1\"/>\n"
    << robot.equalities() << "  </equality>\n"
    << "  <actuator>\n"
    << "    <position name=\"gripper\" joint=\"left_finger_joint\" kp=\"300\" ctrllimited=\"true\" "
    << "ctrlrange=\"0 " << c.finger_open << "\" forcelimited=\"true\" forcerange=\"-15 15\"/>\n"
    << "  </actuator>\n"
    << "</mujoco>\n";
  return x.str();
}

int requireId(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw SimError(std::string("simulator scene has no '") + name + "'");
  }
  return id;
}

}  // namespace

const std::vector<std::string>& XarmSim::jointNames() {
  static const std::vector<std::string> kNames = {"joint1",
                                                  "joint2",
                                                  "joint3",
                                                  "joint4",
                                                  "joint5",
                                                  "joint6",
                                                  "left_finger_joint",
                                                  "right_finger_joint"};
  return kNames;
}

XarmSim::XarmSim(const SimConfig& sim, const std::string& task, const TaskConfig& task_config,
                 const std::string& package_root, bool render)
    : config_(sim), task_(Task::make(task, task_config)) {
  const UrdfMjcf robot = UrdfMjcf::fromFile(
      resolve(package_root, config_.urdf.empty() ? "urdf/xarm6_coder.urdf" : config_.urdf),
      {{"camera_shoulder", config_.shoulder_fovy}, {"camera_gripper", config_.gripper_fovy}});
  scene_xml_ = buildScene(config_, robot, *task_);
  model_ = std::make_unique<MujocoModel>(
      MujocoModel::fromXmlString(scene_xml_, "coder_xarm_" + task + ".xml"));
  const mjModel* m = model_->model();
  mocap_ = m->body_mocapid[requireId(m, mjOBJ_BODY, "mocap")];
  tcp_site_ = requireId(m, mjOBJ_SITE, "link_tcp_site");
  shoulder_camera_ = requireId(m, mjOBJ_CAMERA, "camera_shoulder");
  gripper_camera_ = requireId(m, mjOBJ_CAMERA, "camera_gripper");
  gripper_actuator_ = requireId(m, mjOBJ_ACTUATOR, "gripper");
  for (const auto& name : jointNames()) {
    joint_qpos_.push_back(m->jnt_qposadr[requireId(m, mjOBJ_JOINT, name.c_str())]);
  }
  // The URDF carries no dynamics; the fingers get a stiff, well damped drive
  // (the arm joints keep the converter's defaults).
  mjModel* mutable_model = const_cast<mjModel*>(m);
  for (int i = 6; i < 8; ++i) {
    const int dof = m->jnt_dofadr[requireId(m, mjOBJ_JOINT, jointNames()[i].c_str())];
    mutable_model->dof_damping[dof] = 8.0;
    mutable_model->dof_armature[dof] = 0.01;
  }
  task_->bind(m);
  settleHome();
  if (render) {
    renderer_ =
        std::make_unique<Renderer>(m, config_.image_size, config_.image_size, config_.shadows);
  }
  reset(0);
}

TaskConfig XarmSim::taskConfigFromPackage(const std::string& package_root,
                                          const std::string& task) {
  if (std::find(Task::names().begin(), Task::names().end(), task) == Task::names().end()) {
    Task::make(task, TaskConfig());  // throws the error listing the valid names
  }
  return TaskConfig::load(package_root + "/config/tasks/" + task + ".yaml");
}

std::unique_ptr<XarmSim> XarmSim::fromPackage(const std::string& package_root,
                                              const std::string& task, bool render) {
  return fromPackage(package_root, task, taskConfigFromPackage(package_root, task), render);
}

std::unique_ptr<XarmSim> XarmSim::fromPackage(const std::string& package_root,
                                              const std::string& task,
                                              const TaskConfig& task_config, bool render) {
  return std::make_unique<XarmSim>(SimConfig::load(package_root + "/config/sim.yaml"), task,
                                   task_config, package_root, render);
}

void XarmSim::settleHome() {
  mjModel* m = const_cast<mjModel*>(model_->model());
  mjData* d = model_->data();
  mj_resetData(m, d);
  for (int i = 0; i < 6; ++i) {
    d->qpos[joint_qpos_[i]] = kHomeGuess[i];
  }
  std::copy(config_.home.begin(), config_.home.end(), d->mocap_pos + xyzOffset(mocap_));
  d->ctrl[gripper_actuator_] = config_.finger_open;
  model_->step(1500);
  home_qpos_.assign(d->qpos, d->qpos + m->nq);
}

void XarmSim::reset(std::uint64_t seed) {
  mjModel* m = const_cast<mjModel*>(model_->model());
  mjData* d = model_->data();
  rng_.seed(seed);
  mj_resetData(m, d);
  // The arm and fingers come from the settled home state; the task places
  // its own objects afterwards.
  for (int q : joint_qpos_) {
    d->qpos[q] = home_qpos_[q];
  }
  target_ = config_.home;
  std::copy(target_.begin(), target_.end(), d->mocap_pos + xyzOffset(mocap_));
  d->ctrl[gripper_actuator_] = config_.finger_open;
  task_->reset(m, d, &rng_);
  mj_forward(m, d);
  // Let objects settle on the table before the first observation.
  model_->step(config_.substeps);
  steps_ = 0;
  observation_valid_ = false;
}

SimStep XarmSim::step(const std::vector<float>& action) {
  return step(core::Action::fromVector(action));
}

SimStep XarmSim::step(const core::Action& action) {
  action.validate();
  const auto a = action.toArray();
  for (int i = 0; i < 3; ++i) {
    target_[i] =
        std::clamp(target_[i] + config_.step_size * a[i], config_.box_min[i], config_.box_max[i]);
  }
  mjData* d = model_->data();
  std::copy(target_.begin(), target_.end(), d->mocap_pos + xyzOffset(mocap_));
  d->ctrl[gripper_actuator_] = 0.5 * (a[3] + 1.0) * config_.finger_open;
  model_->step(config_.substeps);
  ++steps_;
  observation_valid_ = false;
  SimStep result;
  result.success = task_->success(model_->model(), d, arm());
  result.reward = result.success ? 1.0F : 0.0F;
  // Success ends the episode only when configured: with SAC's entropy bonus,
  // a terminal success is worth less than staying alive, so by default the
  // episode runs to its time limit and every step in the success state pays 1
  // (as in gym's Fetch tasks).
  result.terminal = result.success && config_.terminate_on_success;
  result.timeout = !result.terminal && steps_ >= task_->config().episode_length;
  result.done = result.terminal || result.timeout;
  return result;
}

const std::vector<std::uint8_t>& XarmSim::observation() {
  if (!renderer_) {
    throw SimError("this simulator was built without rendering");
  }
  if (!observation_valid_) {
    renderer_->render(model_->model(), model_->data(), shoulder_camera_, gripper_camera_,
                      &observation_);
    observation_valid_ = true;
  }
  return observation_;
}

core::Action XarmSim::expertAction() {
  return task_->expert(model_->model(), model_->data(), arm());
}

ArmReadout XarmSim::arm() const {
  const mjData* d = model_->data();
  ArmReadout r;
  const mjtNum* tcp = d->site_xpos + xyzOffset(tcp_site_);
  r.tcp = {tcp[0], tcp[1], tcp[2]};
  r.aperture = d->qpos[joint_qpos_[6]] + d->qpos[joint_qpos_[7]];
  r.step_size = config_.step_size;
  return r;
}

std::vector<double> XarmSim::jointPositions() const {
  std::vector<double> q;
  for (int adr : joint_qpos_) {
    q.push_back(model_->data()->qpos[adr]);
  }
  return q;
}

std::array<double, 3> XarmSim::goal() const { return task_->goal(model_->model(), model_->data()); }

}  // namespace sim
}  // namespace coder
