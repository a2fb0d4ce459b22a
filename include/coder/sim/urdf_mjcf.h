#pragma once

#include <map>
#include <string>

namespace coder {
namespace sim {

/// Per-joint dynamics the URDF does not carry, for the MuJoCo model.
struct JointDynamics {
  double damping = 1.0;   ///< [N m s/rad] or [N s/m]
  double armature = 0.1;  ///< [kg m^2]
};

/// Turns a URDF robot description into the MJCF body tree that the simulator
/// embeds in its scene, so rviz and MuJoCo share one description of the arm.
///
/// Links become bodies (fixed joints nest them), revolute/continuous joints
/// hinges and prismatic joints slides with the URDF limits; visuals become
/// non-colliding geoms, collisions colliding geoms (group 3, hidden);
/// inertials carry over. A mimic joint becomes a joint equality constraint.
class UrdfMjcf {
 public:
  /// @throws SimError naming `source` when the URDF does not parse or uses a
  ///         geometry MuJoCo cannot represent (meshes are not supported).
  /// Links named `<name>_optical_frame` (ROS optical convention) get a MuJoCo
  /// camera `<name>` looking along their z axis, with the vertical field of
  /// view from `camera_fovy` [deg] (45 when not listed).
  static UrdfMjcf fromString(const std::string& urdf, const std::string& source,
                             const std::map<std::string, double>& camera_fovy = {});
  static UrdfMjcf fromFile(const std::string& path,
                           const std::map<std::string, double>& camera_fovy = {});

  /// `<body>` elements of the robot under the URDF root link, indented for
  /// inclusion in a `<worldbody>`. Geoms use the default classes `visual` and
  /// `collision`, which the enclosing MJCF defines.
  const std::string& bodies() const { return bodies_; }
  /// `<joint .../>` equality constraints for mimic joints.
  const std::string& equalities() const { return equalities_; }
  /// Names of the movable joints in tree order.
  const std::map<std::string, int>& jointOrder() const { return joint_order_; }

  /// Dynamics used for every joint (set before fromString to change them).
  static JointDynamics& defaultDynamics();

 private:
  std::string bodies_;
  std::string equalities_;
  std::map<std::string, int> joint_order_;
};

}  // namespace sim
}  // namespace coder
