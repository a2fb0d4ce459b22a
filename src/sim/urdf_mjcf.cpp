#include "coder/sim/urdf_mjcf.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "coder/sim/mujoco_model.h"

namespace coder {
namespace sim {

namespace {

std::string poseAttributes(const urdf::Pose& p) {
  std::ostringstream out;
  out.precision(9);
  out << "pos=\"" << p.position.x << " " << p.position.y << " " << p.position.z << "\" quat=\""
      << p.rotation.w << " " << p.rotation.x << " " << p.rotation.y << " " << p.rotation.z << "\"";
  return out.str();
}

std::string geometryAttributes(const urdf::GeometrySharedPtr& g, const std::string& source,
                               const std::string& link) {
  std::ostringstream out;
  out.precision(9);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto* box = static_cast<const urdf::Box*>(g.get());
      out << "type=\"box\" size=\"" << box->dim.x / 2 << " " << box->dim.y / 2 << " "
          << box->dim.z / 2 << "\"";
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto* c = static_cast<const urdf::Cylinder*>(g.get());
      out << "type=\"cylinder\" size=\"" << c->radius << " " << c->length / 2 << "\"";
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto* s = static_cast<const urdf::Sphere*>(g.get());
      out << "type=\"sphere\" size=\"" << s->radius << "\"";
      break;
    }
    default:
      throw SimError(source + ": link '" + link +
                     "' uses a mesh; the simulator supports box, cylinder and sphere geometry");
  }
  return out.str();
}

struct EmitContext {
  std::string source;
  const std::map<std::string, double>* camera_fovy;
  std::map<std::string, int>* joints;
};

void emitLink(const urdf::LinkConstSharedPtr& link, const EmitContext& ctx, int depth,
              std::ostringstream* out) {
  const std::string& source = ctx.source;
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  const JointDynamics& dyn = UrdfMjcf::defaultDynamics();
  *out << indent << "<body name=\"" << link->name << "\" "
       << poseAttributes(link->parent_joint->parent_to_joint_origin_transform) << ">\n";
  const auto& joint = link->parent_joint;
  if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS ||
      joint->type == urdf::Joint::PRISMATIC) {
    *out << indent << "  <joint name=\"" << joint->name << "\" type=\""
         << (joint->type == urdf::Joint::PRISMATIC ? "slide" : "hinge") << "\" axis=\""
         << joint->axis.x << " " << joint->axis.y << " " << joint->axis.z << "\"";
    if (joint->type != urdf::Joint::CONTINUOUS && joint->limits) {
      *out << " limited=\"true\" range=\"" << joint->limits->lower << " " << joint->limits->upper
           << "\"";
    }
    *out << " damping=\"" << dyn.damping << "\" armature=\"" << dyn.armature << "\"/>\n";
    ctx.joints->emplace(joint->name, static_cast<int>(ctx.joints->size()));
  } else if (joint->type != urdf::Joint::FIXED) {
    throw SimError(source + ": joint '" + joint->name +
                   "' has a type the simulator does not support (revolute, continuous, "
                   "prismatic and fixed are)");
  }
  if (link->inertial) {
    const auto& in = *link->inertial;
    const auto& o = in.origin;
    const bool rotated = std::abs(o.rotation.w) < 1.0 - 1e-12;
    *out << indent << "  <inertial pos=\"" << o.position.x << " " << o.position.y << " "
         << o.position.z << "\" mass=\"" << in.mass << "\"";
    if (!rotated) {
      *out << " fullinertia=\"" << in.ixx << " " << in.iyy << " " << in.izz << " " << in.ixy << " "
           << in.ixz << " " << in.iyz << "\"/>\n";
    } else if (in.ixy == 0.0 && in.ixz == 0.0 && in.iyz == 0.0) {
      *out << " quat=\"" << o.rotation.w << " " << o.rotation.x << " " << o.rotation.y << " "
           << o.rotation.z << "\" diaginertia=\"" << in.ixx << " " << in.iyy << " " << in.izz
           << "\"/>\n";
    } else {
      throw SimError(source + ": link '" + link->name +
                     "' has a rotated inertial frame with products of inertia; give the "
                     "inertia in the link frame or as principal moments");
    }
  }
  for (const auto& visual : link->visual_array) {
    *out << indent << "  <geom class=\"visual\" " << poseAttributes(visual->origin) << " "
         << geometryAttributes(visual->geometry, source, link->name);
    if (visual->material) {
      const auto& c = visual->material->color;
      *out << " rgba=\"" << c.r << " " << c.g << " " << c.b << " " << c.a << "\"";
    }
    *out << "/>\n";
  }
  for (const auto& collision : link->collision_array) {
    *out << indent << "  <geom class=\"collision\" name=\"" << link->name << "_collision"
         << "\" " << poseAttributes(collision->origin) << " "
         << geometryAttributes(collision->geometry, source, link->name) << "/>\n";
  }
  *out << indent << "  <site name=\"" << link->name << "_site\" size=\"0.005\" group=\"4\"/>\n";
  const std::string suffix = "_optical_frame";
  if (link->name.size() > suffix.size() &&
      link->name.compare(link->name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string camera = link->name.substr(0, link->name.size() - suffix.size());
    const auto fovy = ctx.camera_fovy->find(camera);
    // A MuJoCo camera looks along -z with +y up: the optical frame turned
    // half a turn about x.
    *out << indent << "  <camera name=\"" << camera << "\" quat=\"0 1 0 0\" fovy=\""
         << (fovy != ctx.camera_fovy->end() ? fovy->second : 45.0) << "\"/>\n";
  }
  for (const auto& child : link->child_links) {
    emitLink(child, ctx, depth + 1, out);
  }
  *out << indent << "</body>\n";
}

}  // namespace

JointDynamics& UrdfMjcf::defaultDynamics() {
  static JointDynamics dynamics;
  return dynamics;
}

UrdfMjcf UrdfMjcf::fromString(const std::string& urdf, const std::string& source,
                              const std::map<std::string, double>& camera_fovy) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf);
  } catch (const std::exception& e) {
    throw SimError(source + ": URDF does not parse: " + e.what());
  }
  if (!model) {
    throw SimError(source + ": URDF does not parse (see the urdfdom messages above)");
  }
  UrdfMjcf out;
  std::ostringstream bodies;
  std::ostringstream equalities;
  const EmitContext ctx{source, &camera_fovy, &out.joint_order_};
  for (const auto& child : model->getRoot()->child_links) {
    emitLink(child, ctx, 2, &bodies);
  }
  for (const auto& entry : model->joints_) {
    const auto& joint = entry.second;
    if (joint->mimic) {
      equalities << "    <joint joint1=\"" << joint->name << "\" joint2=\""
                 << joint->mimic->joint_name << "\" polycoef=\"" << joint->mimic->offset << " "
                 << joint->mimic->multiplier << " 0 0 0\"/>\n";
    }
  }
  out.bodies_ = bodies.str();
  out.equalities_ = equalities.str();
  return out;
}

UrdfMjcf UrdfMjcf::fromFile(const std::string& path,
                            const std::map<std::string, double>& camera_fovy) {
  std::ifstream in(path);
  if (!in) {
    throw SimError(path + ": URDF file not found or not readable");
  }
  std::stringstream text;
  text << in.rdbuf();
  return fromString(text.str(), path, camera_fovy);
}

}  // namespace sim
}  // namespace coder
