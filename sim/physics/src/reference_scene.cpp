#include "ajar/physics/reference_scene.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <vector>

#include "ajar/robot/start_grasp.h"
#include "bullet_convert.h"

namespace ajar::physics {

using internal::ToBt;
using internal::ToBtQuat;
using internal::ToBtTransform;

namespace {
// The yardstick's arm is the LWR, whose inertias are diagonal in its link frames.
btVector3 Diagonal(const geometry::ChainLink& link) {
  const Eigen::Matrix3d& I = link.inertial.I_C_L;
  return btVector3(I(0, 0), I(1, 1), I(2, 2));
}
}  // namespace

std::optional<ReferenceStart> ReferenceStartOn(const geometry::KinematicChain& chain,
                                               const robot::RobotSpec& robot,
                                               const config::MechanismSpec& door,
                                               const Eigen::Vector3d& gravity_W) {
  const auto grasp = robot::SolveStartGrasp(chain, robot, door.p_WH,
                                            robot::StartGraspSeed(chain, robot, door.p_WH));
  if (!grasp) return std::nullopt;
  ReferenceStart start{grasp->q, controller::VectorJ(chain.num_joints())};
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, robot.X_WB, start.q_rad, &data);
  geometry::GravityTorques(chain, data, gravity_W, &start.g_Nm);
  return start;
}

struct ReferenceArmAndDoor::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::unique_ptr<btMultiBody> arm, door;
  double dt = 0;

  btCollisionShape* Shape(const geometry::CollisionShape& part) {
    using Kind = geometry::CollisionShape::Kind;
    std::unique_ptr<btCollisionShape> shape;
    if (part.kind == Kind::kBox) {
      shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(part.box_size_m / 2)));
    } else if (part.kind == Kind::kCylinder) {
      shape = std::make_unique<btCylinderShapeZ>(
          btVector3(part.radius_m, part.radius_m, part.length_m / 2));
    } else if (part.kind == Kind::kSphere) {
      shape = std::make_unique<btSphereShape>(part.radius_m);
    } else {
      auto hull = std::make_unique<btConvexHullShape>();
      if (part.hull)
        for (const Eigen::Vector3d& v : part.hull->vertices) hull->addPoint(ToBt(v), false);
      hull->recalcLocalAabb();
      shape = std::move(hull);
    }
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  // Collision groups: the arm's links meet the door, except the hand's last two, which hold it.
  static constexpr int kArm = 1 << 6, kHand = 1 << 7, kDoor = 1 << 8;

  void Collider(btMultiBody* body, int link, const std::vector<geometry::CollisionShape>& parts,
                const Eigen::Isometry3d& X_CL, int group, int mask) {
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& part : parts)
      compound->addChildShape(ToBtTransform(X_CL * part.X_LS), Shape(part));
    shapes.push_back(std::move(compound));
    colliders.push_back(std::make_unique<btMultiBodyLinkCollider>(body, link));
    btMultiBodyLinkCollider* col = colliders.back().get();
    col->setCollisionShape(shapes.back().get());
    world.addCollisionObject(col, group, mask);
    if (link < 0) body->setBaseCollider(col);
    else body->getLink(link).m_collider = col;
  }

  void AddConstraint(std::unique_ptr<btMultiBodyConstraint> c) {
    world.addMultiBodyConstraint(c.get());
    constraints.push_back(std::move(c));
  }
};

ReferenceArmAndDoor::ReferenceArmAndDoor(const geometry::KinematicChain& chain,
                                         const Eigen::Isometry3d& X_WB,
                                         const controller::VectorJ& q0,
                                         const config::MechanismSpec& door,
                                         const Eigen::Vector3d& gravity_W, double time_step_s)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dt = time_step_s;
  m.world.setGravity(ToBt(gravity_W));

  // The arm: fixed base, one link per joint, each link frame at its centre of mass.
  const auto& links = chain.links();
  const auto& joints = chain.joints();
  const int n = chain.num_joints();
  m.arm = std::make_unique<btMultiBody>(n, links[0].inertial.mass_kg, Diagonal(links[0]),
                                        true, false);
  Eigen::Isometry3d X_WBc = X_WB;
  X_WBc.translation() += X_WB.linear() * links[0].inertial.p_LC;
  m.arm->setBaseWorldTransform(ToBtTransform(X_WBc));
  for (int i = 0; i < n; ++i) {
    const geometry::ChainJoint& joint = joints[i];
    const btQuaternion rot = ToBtQuat(Eigen::Matrix3d(joint.X_PJ.linear().transpose()));
    const btVector3 to_pivot =
        ToBt(Eigen::Vector3d(joint.X_PJ.translation() - links[i].inertial.p_LC));
    m.arm->setupRevolute(i, links[i + 1].inertial.mass_kg, Diagonal(links[i + 1]), i - 1,
                         rot, ToBt(joint.axis_J), to_pivot, ToBt(links[i + 1].inertial.p_LC),
                         true);
  }
  m.arm->finalizeMultiDof();
  m.world.addMultiBody(m.arm.get());
  for (int i = 0; i < n; ++i) m.arm->setJointPos(i, q0[i]);
  for (int k = 0; k <= n; ++k) {
    if (links[k].collisions.empty()) continue;
    const bool hand = k >= n - 1;
    m.Collider(m.arm.get(), k - 1, links[k].collisions,
               Eigen::Isometry3d(Eigen::Translation3d(-links[k].inertial.p_LC)),
               hand ? Impl::kHand : Impl::kArm, hand ? 0 : Impl::kDoor);
  }
  for (int i = 0; i < n; ++i)
    m.AddConstraint(std::make_unique<btMultiBodyJointLimitConstraint>(m.arm.get(), i,
                                                                      joints[i].lower,
                                                                      joints[i].upper));

  // The door: one revolute link in the principal frame P of its inertia.
  const internal::BulletLinkFrame principal = internal::EigenFrame(door.inertial);
  const Eigen::Isometry3d& X_MP = principal.X_LB;
  const Eigen::Isometry3d X_WP = door.X_WM * X_MP;
  const Eigen::Matrix3d R_PW = X_WP.linear().transpose();
  m.door = std::make_unique<btMultiBody>(1, 0.0, btVector3(0, 0, 0), true, false);
  m.door->setupRevolute(0, door.inertial.mass_kg, principal.inertia, -1, ToBtQuat(R_PW),
                        ToBt(Eigen::Vector3d(R_PW * door.axis_W)), ToBt(door.p_WA),
                        ToBt(Eigen::Vector3d(R_PW * (X_WP.translation() - door.p_WA))), true);
  m.door->finalizeMultiDof();
  m.world.addMultiBody(m.door.get());
  std::vector<geometry::CollisionShape> parts = door.shapes;
  if (door.handle_shape) parts.push_back(*door.handle_shape);
  m.Collider(m.door.get(), 0, parts, X_MP.inverse(), Impl::kDoor, Impl::kArm);
  m.AddConstraint(
      std::make_unique<btMultiBodyJointLimitConstraint>(m.door.get(), 0, door.lower, door.upper));

  // Both bodies' link transforms, then the grasp where the hand's tool point is.
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  for (btMultiBody* body : {m.arm.get(), m.door.get()}) {
    body->forwardKinematics(scratch_q, scratch_v);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
  }
  const btVector3 pivot_in_hand =
      ToBt(Eigen::Vector3d(chain.X_LE().translation() - links[n].inertial.p_LC));
  const btVector3 p_WE = m.arm->localPosToWorld(n - 1, pivot_in_hand);
  const btVector3 pivot_in_door = m.door->worldPosToLocal(0, p_WE);
  m.AddConstraint(std::make_unique<btMultiBodyPoint2Point>(m.arm.get(), n - 1, m.door.get(), 0,
                                                           pivot_in_hand, pivot_in_door));
}

ReferenceArmAndDoor::~ReferenceArmAndDoor() {
  Impl& m = *impl_;
  for (auto& c : m.constraints) m.world.removeMultiBodyConstraint(c.get());
  for (auto& c : m.colliders) m.world.removeCollisionObject(c.get());
  m.world.removeMultiBody(m.door.get());
  m.world.removeMultiBody(m.arm.get());
}

void ReferenceArmAndDoor::SetArmTorques(const controller::VectorJ& tau_Nm) {
  for (int i = 0; i < tau_Nm.size(); ++i) impl_->arm->addJointTorque(i, tau_Nm[i]);
}

void ReferenceArmAndDoor::Step() { impl_->world.stepSimulation(impl_->dt, 0); }

double ReferenceArmAndDoor::door_angle_rad() const { return impl_->door->getJointPos(0); }

}  // namespace ajar::physics
