#include "envs/physics/urdf_loader.h"

#include "envs/physics/mesh_loader.h"

#include "common/input_file.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace mb {

namespace {

/// Collects urdfdom's error messages so that the exception can name them.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

Geometry toGeometry(const urdf::GeometrySharedPtr& geom, const urdf::Pose& origin, const std::string& urdf_path,
                    const std::string& link) {
  Geometry g;
  g.origin = toIsometry(origin);
  if (!geom) throw std::runtime_error(urdf_path + ": link '" + link + "' has an element without geometry");
  switch (geom->type) {
    case urdf::Geometry::BOX: {
      auto* b = static_cast<urdf::Box*>(geom.get());
      g.kind = Geometry::Kind::Box;
      g.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      break;
    }
    case urdf::Geometry::SPHERE: {
      g.kind = Geometry::Kind::Sphere;
      g.size = Eigen::Vector3d(static_cast<urdf::Sphere*>(geom.get())->radius, 0, 0);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto* c = static_cast<urdf::Cylinder*>(geom.get());
      g.kind = Geometry::Kind::Cylinder;
      g.size = Eigen::Vector3d(c->radius, c->length, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      auto* m = static_cast<urdf::Mesh*>(geom.get());
      std::filesystem::path file(m->filename);
      if (m->filename.rfind("package://", 0) == 0)
        throw std::runtime_error(urdf_path + ": link '" + link + "': package:// mesh paths are not supported ('" +
                                 m->filename + "'); give a path relative to the URDF");
      if (file.is_relative()) file = std::filesystem::path(urdf_path).parent_path() / file;
      try {
        loadMesh(file.string(), Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z), g);
      } catch (const std::exception& e) {
        throw std::runtime_error(urdf_path + ": link '" + link + "': " + e.what());
      }
      break;
    }
  }
  return g;
}

/// Throws std::runtime_error naming `path` and the byte offset of the first NUL byte or malformed
/// UTF-8 sequence of `text` (a lead byte whose continuation bytes are missing, a stray continuation
/// byte, 0xC0/0xC1 or 0xF5-0xFF). TinyXML, urdfdom's parser, steps over a multi-byte sequence by its
/// lead byte's length without looking for the end of the text, so a truncated sequence at the end
/// makes it read past its buffer (found by tests/fuzz/urdf_fuzz.cpp); a NUL would silently end the text.
void requireUtf8(const std::string& text, const std::string& path) {
  const auto fail = [&](std::size_t at, const std::string& what) {
    throw std::runtime_error(path + ": invalid URDF: " + what + " at byte " + std::to_string(at));
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead == 0) fail(i, "a NUL byte");
    const std::size_t length = lead < 0x80 ? 1 : lead >= 0xC2 && lead <= 0xDF ? 2 : lead >= 0xE0 && lead <= 0xEF ? 3
                               : lead >= 0xF0 && lead <= 0xF4 ? 4 : 0;
    if (length == 0) fail(i, "a byte that cannot start a UTF-8 character");
    if (i + length > text.size()) fail(i, "a UTF-8 character cut off by the end of the file");
    for (std::size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) fail(i, "a malformed UTF-8 character");
    i += length;
  }
}

}  // namespace

BodyModel loadUrdf(const std::string& path, bool fixed_base) {
  // A folder or device is an error naming it, not urdfdom's; the text is checked before TinyXML sees it.
  const std::string text = readFileBytes(path, "URDF", std::uintmax_t(64) << 20);
  requireUtf8(text, path);
  urdf::ModelInterfaceSharedPtr urdf;
  std::string messages;
  {
    static std::mutex console_mutex;  // console_bridge's handler is process-wide
    std::lock_guard<std::mutex> lock(console_mutex);
    CaptureHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(text);
    console_bridge::restorePreviousOutputHandler();
    messages = handler.messages;
  }
  if (!urdf) throw std::runtime_error(path + ": invalid URDF" + (messages.empty() ? "" : ": " + messages));

  BodyModel body;
  body.name = urdf->getName();
  body.source = path;
  body.fixed_base = fixed_base;

  std::map<std::string, urdf::Material> materials;
  for (const auto& [name, mat] : urdf->materials_) materials[name] = *mat;

  // Breadth-first from the root so that every parent precedes its children.
  std::deque<std::pair<urdf::LinkConstSharedPtr, int>> queue{{urdf->getRoot(), -1}};
  while (!queue.empty()) {
    auto [link, parent] = queue.front();
    queue.pop_front();
    LinkModel lm;
    lm.name = link->name;
    lm.parent = parent;
    lm.joint = parent < 0 ? (fixed_base ? JointType::Fixed : JointType::Floating) : JointType::Fixed;
    if (parent >= 0) {
      const auto& j = *link->parent_joint;
      lm.joint_name = j.name;
      lm.parent_to_joint = toIsometry(j.parent_to_joint_origin_transform);
      Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
      switch (j.type) {
        case urdf::Joint::REVOLUTE: lm.joint = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: lm.joint = JointType::Revolute; break;
        case urdf::Joint::PRISMATIC: lm.joint = JointType::Prismatic; break;
        case urdf::Joint::FIXED: lm.joint = JointType::Fixed; break;
        default:
          throw std::runtime_error(path + ": joint '" + j.name + "' has a type the simulator does not support " +
                                   "(only revolute, continuous, prismatic and fixed)");
      }
      if (lm.movable()) {
        if (axis.norm() < 1e-9) throw std::runtime_error(path + ": joint '" + j.name + "' has a zero axis");
        lm.axis = axis.normalized();
        if (j.limits && j.type != urdf::Joint::CONTINUOUS) {
          lm.lower = j.limits->lower;
          lm.upper = j.limits->upper;
        } else {
          lm.lower = 1;
          lm.upper = -1;  // unlimited
        }
        if (j.limits) {
          lm.effort = j.limits->effort;
          lm.velocity = j.limits->velocity;
        }
        if (j.dynamics) {
          lm.damping = j.dynamics->damping;
          lm.friction = j.dynamics->friction;
        }
      }
    }
    if (link->inertial) {
      const auto& in = *link->inertial;
      lm.mass = in.mass;
      const Eigen::Isometry3d frame = toIsometry(in.origin);
      lm.com = frame.translation();
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      // Moments about link-frame axes; off-diagonal products are dropped (documented in docs/).
      lm.inertia = (frame.linear() * inertia * frame.linear().transpose()).diagonal();
    }
    if (lm.mass <= 0 && !(parent < 0 && fixed_base))
      throw std::runtime_error(path + ": link '" + lm.name + "' needs an <inertial> with a positive mass");
    if (lm.mass > 0 && lm.inertia.minCoeff() <= 0)
      throw std::runtime_error(path + ": link '" + lm.name + "' needs positive principal inertia moments");
    for (const auto& v : link->visual_array) {
      Geometry g = toGeometry(v->geometry, v->origin, path, lm.name);
      urdf::MaterialSharedPtr mat = v->material;
      if (!mat && materials.count(v->material_name)) mat = std::make_shared<urdf::Material>(materials[v->material_name]);
      if (mat) g.rgba = Eigen::Vector4f(mat->color.r, mat->color.g, mat->color.b, mat->color.a);
      lm.visuals.push_back(std::move(g));
    }
    for (const auto& c : link->collision_array) lm.collisions.push_back(toGeometry(c->geometry, c->origin, path, lm.name));
    const int index = static_cast<int>(body.links.size());
    body.links.push_back(std::move(lm));
    for (const auto& child : link->child_links) queue.emplace_back(child, index);
  }
  return body;
}

}  // namespace mb
