#include "mujoco_reference.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

namespace ajar::bench {

namespace {

// MuJoCo's contact filter (contype of one AND conaffinity of the other): the arm's links meet the
// door, the hand's last two links, which hold it, meet nothing, and the arm is not tested against
// itself, as in physics::ReferenceArmAndDoor.
constexpr const char* kArmContact = R"( contype="2" conaffinity="0")";
constexpr const char* kHandContact = R"( contype="0" conaffinity="0")";
constexpr const char* kDoorContact = R"( contype="0" conaffinity="2")";

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// Numbers separated by spaces, each to the bit.
std::string Numbers(std::initializer_list<double> values) {
  std::string text;
  for (double x : values) text += (text.empty() ? "" : " ") + Number(x);
  return text;
}

std::string Vec(const Eigen::Vector3d& v) { return Numbers({v.x(), v.y(), v.z()}); }

// pos and quat (MuJoCo's w x y z) of a frame in its parent.
std::string Pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return R"( pos=")" + Vec(X.translation()) + R"(" quat=")" +
         Numbers({q.w(), q.x(), q.y(), q.z()}) + "\"";
}

std::string InertialXml(const geometry::Inertial& inertial) {
  if (!(inertial.mass_kg > 0)) return "";
  const Eigen::Matrix3d& I = inertial.I_C_L;
  return R"(<inertial pos=")" + Vec(inertial.p_LC) + R"(" mass=")" + Number(inertial.mass_kg) +
         R"(" fullinertia=")" + Numbers({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}) +
         "\"/>\n";
}

std::string GeomXml(const geometry::CollisionShape& shape, const char* contact) {
  using Kind = geometry::CollisionShape::Kind;
  std::string type, size;
  switch (shape.kind) {
    case Kind::kBox:
      type = "box";
      size = Vec(shape.box_size_m / 2);
      break;
    case Kind::kCylinder:
      type = "cylinder";  // along z, as the shape's S frame has it
      size = Numbers({shape.radius_m, shape.length_m / 2});
      break;
    case Kind::kSphere:
      type = "sphere";
      size = Number(shape.radius_m);
      break;
    case Kind::kConvex:
      // MuJoCo re-centres a mesh on its own inertial frame: primitives only, so that the peer's
      // geometry is the chain's without a transform to get right.
      throw std::invalid_argument("the MuJoCo reference scene takes box, cylinder and sphere "
                                  "shapes only, not the mesh " + shape.mesh_file);
  }
  return "<geom type=\"" + type + "\" size=\"" + size + "\"" + Pose(shape.X_LS) + contact + "/>\n";
}

std::string JointXml(const std::string& name, geometry::JointType type, const Eigen::Vector3d& pos,
                     const Eigen::Vector3d& axis, double lower, double upper) {
  if (type != geometry::JointType::kRevolute && type != geometry::JointType::kPrismatic)
    throw std::invalid_argument("the MuJoCo reference scene takes revolute and prismatic joints");
  std::string xml = "<joint name=\"" + name + "\" type=\"" +
                    (type == geometry::JointType::kRevolute ? "hinge" : "slide") + "\" pos=\"" +
                    Vec(pos) + "\" axis=\"" + Vec(axis) + "\"";
  if (std::isfinite(lower) && std::isfinite(upper))
    xml += R"( limited="true" range=")" + Numbers({lower, upper}) + "\"";
  return xml + "/>\n";
}

}  // namespace

std::string MujocoArmAndDoorXml(const geometry::KinematicChain& chain,
                                const Eigen::Isometry3d& X_WB, const config::MechanismSpec& door,
                                const Eigen::Vector3d& gravity_W, double time_step_s) {
  const int n = chain.num_joints();
  const auto& links = chain.links();
  const auto& joints = chain.joints();
  std::ostringstream xml;
  xml << "<mujoco model=\"ajar_arm_and_door\">\n"
      << "<compiler angle=\"radian\"/>\n"
      << "<option timestep=\"" << Number(time_step_s) << "\" gravity=\"" << Vec(gravity_W)
      << "\"/>\n"
      << "<worldbody>\n";
  // The arm: a body per chain link in the link's frame, link k + 1 in link k's at joint k's pose.
  for (int k = 0; k <= n; ++k) {
    const Eigen::Isometry3d X_PL = k == 0 ? X_WB : joints[static_cast<std::size_t>(k - 1)].X_PJ;
    xml << "<body name=\"link" << k << "\"" << Pose(X_PL) << ">\n";
    if (k > 0) {
      const geometry::ChainJoint& joint = joints[static_cast<std::size_t>(k - 1)];
      xml << JointXml("joint" + std::to_string(k - 1), joint.type, Eigen::Vector3d::Zero(),
                      joint.axis_J, joint.lower, joint.upper);
    }
    xml << InertialXml(links[static_cast<std::size_t>(k)].inertial);
    for (const geometry::CollisionShape& shape : links[static_cast<std::size_t>(k)].collisions)
      xml << GeomXml(shape, k >= n - 1 ? kHandContact : kArmContact);
  }
  for (int k = 0; k <= n; ++k) xml << "</body>\n";
  // The door: its body frame M closed, the hinge (or slide) through p_WA along axis_W.
  const Eigen::Isometry3d X_MW = door.X_WM.inverse();
  const bool slides = door.type == config::MechanismSpec::Type::kPrismatic;
  xml << "<body name=\"door\"" << Pose(door.X_WM) << ">\n"
      << JointXml("door", slides ? geometry::JointType::kPrismatic : geometry::JointType::kRevolute,
                  X_MW * door.p_WA, X_MW.linear() * door.axis_W, door.lower, door.upper)
      << InertialXml(door.inertial);
  for (const geometry::CollisionShape& shape : door.shapes) xml << GeomXml(shape, kDoorContact);
  if (door.handle_shape) xml << GeomXml(*door.handle_shape, kDoorContact);
  xml << "</body>\n</worldbody>\n";
  // The grasp: the hand's tool point joined to the door where it is at the start (the door's
  // anchor is set from the start configuration once the model is built).
  xml << "<equality><connect body1=\"link" << n << "\" body2=\"door\" anchor=\""
      << Vec(chain.X_LE().translation()) << "\"/></equality>\n</mujoco>\n";
  return xml.str();
}

// The arm's joints come first in the model, one degree of freedom each: its qpos and dofs are
// 0 .. n - 1 (MujocoArmAndDoorXml writes them before the door's).
struct MujocoArmAndDoor::Impl {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int n = 0;
  int hand_body = 0, door_body = 0, door_qpos = 0;

  Eigen::Vector3d BodyPoint_W(int body, const mjtNum* p_body) const {
    Eigen::Vector3d p_W;
    mju_mulMatVec(p_W.data(), data->xmat + 9 * body, p_body, 3, 3);
    return p_W + Eigen::Vector3d(data->xpos + 3 * body);
  }
};

MujocoArmAndDoor::MujocoArmAndDoor(const geometry::KinematicChain& chain,
                                   const Eigen::Isometry3d& X_WB, const controller::VectorJ& q0,
                                   const config::MechanismSpec& door,
                                   const Eigen::Vector3d& gravity_W, double time_step_s)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const std::string xml = MujocoArmAndDoorXml(chain, X_WB, door, gravity_W, time_step_s);
  // Through a file, which every MuJoCo version's mj_loadXML reads (the in-memory file system's
  // calls changed between versions).
  std::string path_text =
      (std::filesystem::temp_directory_path() / "ajar_mujoco_XXXXXX").string();
  char* path = path_text.data();
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("MuJoCo: cannot write the model file " + path_text);
  const bool written = write(fd, xml.data(), xml.size()) == static_cast<ssize_t>(xml.size());
  close(fd);
  char error[1000] = "";
  m.model = written ? mj_loadXML(path, nullptr, error, sizeof error) : nullptr;
  unlink(path);
  if (m.model == nullptr)
    throw std::runtime_error(std::string("MuJoCo: ") + (written ? error : "cannot write the model"));
  m.data = mj_makeData(m.model);
  m.n = chain.num_joints();
  m.hand_body = mj_name2id(m.model, mjOBJ_BODY, ("link" + std::to_string(m.n)).c_str());
  m.door_body = mj_name2id(m.model, mjOBJ_BODY, "door");
  m.door_qpos = m.model->jnt_qposadr[mj_name2id(m.model, mjOBJ_JOINT, "door")];
  for (int i = 0; i < m.n; ++i) m.data->qpos[i] = q0[i];
  mj_forward(m.model, m.data);
  // MuJoCo places a connect's second anchor from the model's zero configuration; the grasp holds
  // the handle where the hand is at q0.
  mjtNum* anchors = m.model->eq_data;  // the one equality: body1's anchor, then body2's
  const Eigen::Vector3d p_WE = m.BodyPoint_W(m.hand_body, anchors);
  const Eigen::Vector3d r_W = p_WE - Eigen::Vector3d(m.data->xpos + 3 * m.door_body);
  mju_mulMatTVec(anchors + 3, m.data->xmat + 9 * m.door_body, r_W.data(), 3, 3);
}

MujocoArmAndDoor::~MujocoArmAndDoor() {
  mj_deleteData(impl_->data);
  mj_deleteModel(impl_->model);
}

void MujocoArmAndDoor::SetArmTorques(const controller::VectorJ& tau_Nm) {
  for (int i = 0; i < tau_Nm.size(); ++i) impl_->data->qfrc_applied[i] = tau_Nm[i];
}

void MujocoArmAndDoor::Step() { mj_step(impl_->model, impl_->data); }

double MujocoArmAndDoor::door_angle_rad() const { return impl_->data->qpos[impl_->door_qpos]; }

controller::VectorJ MujocoArmAndDoor::arm_q() const {
  controller::VectorJ q(impl_->n);
  for (int i = 0; i < impl_->n; ++i) q[i] = impl_->data->qpos[i];
  return q;
}

double MujocoArmAndDoor::grasp_error_m() const {
  const Impl& m = *impl_;
  const mjtNum* anchors = m.model->eq_data;
  return (m.BodyPoint_W(m.hand_body, anchors) - m.BodyPoint_W(m.door_body, anchors + 3)).norm();
}

}  // namespace ajar::bench
