#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <map>

#include "coder/sim/mujoco_model.h"
#include "coder/sim/urdf_mjcf.h"

namespace coder {
namespace sim {
namespace {

const std::string kUrdf = std::string(CODER_SOURCE_DIR) + "/urdf/xarm6_coder.urdf";

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  return t;
}

// Forward kinematics straight from the parsed URDF, independent of MuJoCo.
Eigen::Isometry3d urdfPose(const urdf::ModelInterface& model, const std::string& link,
                           const std::map<std::string, double>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (auto l = model.getLink(link); l->parent_joint; l = l->getParent()) {
    const auto& j = *l->parent_joint;
    Eigen::Isometry3d joint = toIsometry(j.parent_to_joint_origin_transform);
    const auto it = q.find(j.name);
    const double v = it == q.end() ? 0.0 : it->second;
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      joint.rotate(Eigen::AngleAxisd(v, axis));
    } else if (j.type == urdf::Joint::PRISMATIC) {
      joint.translate(v * axis);
    }
    t = joint * t;
  }
  return t;
}

TEST(UrdfMjcf, SimulatedPosesMatchUrdfForwardKinematics) {
  const UrdfMjcf robot = UrdfMjcf::fromFile(kUrdf);
  MujocoModel m = MujocoModel::fromXmlString(
      "<mujoco><default><default class='visual'/><default class='collision'/></default>"
      "<worldbody>" +
          robot.bodies() + "</worldbody></mujoco>",
      "robot_only.xml");
  const auto model = urdf::parseURDFFile(kUrdf);
  ASSERT_TRUE(model);
  const std::vector<std::map<std::string, double>> configs = {
      {},
      {{"joint1", 0.3},
       {"joint2", -0.4},
       {"joint3", -0.8},
       {"joint4", 0.2},
       {"joint5", 1.2},
       {"joint6", -0.5},
       {"left_finger_joint", 0.02}},
      {{"joint1", -1.0}, {"joint2", 0.5}, {"joint3", -1.5}, {"joint5", 1.0}, {"joint6", 0.7}}};
  for (std::size_t c = 0; c < configs.size(); ++c) {
    m.reset();
    for (const auto& jq : configs[c]) {
      const int id = mj_name2id(m.model(), mjOBJ_JOINT, jq.first.c_str());
      ASSERT_GE(id, 0) << jq.first;
      m.data()->qpos[m.model()->jnt_qposadr[id]] = jq.second;
    }
    mj_kinematics(m.model(), m.data());
    for (const std::string link : {"link_tcp", "left_finger", "camera_gripper_optical_frame",
                                   "camera_shoulder_optical_frame"}) {
      const Eigen::Isometry3d expected = urdfPose(*model, link, configs[c]);
      const int site = mj_name2id(m.model(), mjOBJ_SITE, (link + "_site").c_str());
      ASSERT_GE(site, 0) << link;
      const double* p = m.data()->site_xpos + 3 * site;
      EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - expected.translation()).norm(), 0.0, 1e-6)
          << link << " in configuration " << c;
      Eigen::Matrix3d r;
      const double* x = m.data()->site_xmat + 9 * site;
      r << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
      EXPECT_NEAR((r - expected.rotation()).norm(), 0.0, 1e-6) << link << " in configuration " << c;
    }
  }
}

TEST(UrdfMjcf, CamerasAreCreatedForOpticalFrames) {
  const UrdfMjcf robot = UrdfMjcf::fromFile(kUrdf, {{"camera_gripper", 70.0}});
  EXPECT_NE(robot.bodies().find("<camera name=\"camera_gripper\" quat=\"0 1 0 0\" fovy=\"70\""),
            std::string::npos);
  EXPECT_NE(robot.bodies().find("<camera name=\"camera_shoulder\""), std::string::npos);
  EXPECT_NE(robot.equalities().find("joint1=\"right_finger_joint\" joint2=\"left_finger_joint\""),
            std::string::npos);
}

TEST(UrdfMjcf, BadDescriptionsAreNamed) {
  EXPECT_THROW(UrdfMjcf::fromString("<robot name='x'><link name='a'/>", "broken.urdf"), SimError);
  try {
    UrdfMjcf::fromString(
        "<robot name='m'><link name='a'/><link name='b'><visual><geometry><mesh "
        "filename='x.stl'/></geometry></visual></link><joint name='j' type='fixed'><parent "
        "link='a'/><child link='b'/></joint></robot>",
        "mesh.urdf");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.urdf: link 'b' uses a mesh"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(UrdfMjcf::fromFile("/nonexistent/robot.urdf"), SimError);
}

}  // namespace
}  // namespace sim
}  // namespace coder
