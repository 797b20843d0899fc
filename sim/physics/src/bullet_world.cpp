#include "ajar/physics/bullet_world.h"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

namespace ajar::physics {

using config::FurnitureSpec;
using config::MechanismSpec;
using robot::MobileBaseSpec;

namespace {

// Collision groups: the arm meets furniture and mechanisms; mechanisms and furniture do not meet
// each other (their joints already hold them, and a closed door may touch its carcass).
constexpr int kGroupArm = 1 << 6;
constexpr int kGroupMechanism = 1 << 7;
constexpr int kGroupFurniture = 1 << 8;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
btTransform ToBtTransform(const Eigen::Isometry3d& X) {
  return btTransform(ToBtQuat(X.linear()), ToBt(Eigen::Vector3d(X.translation())));
}
Eigen::Isometry3d ToEigen(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

// Bullet wants a link's inertia diagonal in its frame; the chain gives it about the COM in link axes.
btVector3 DiagonalInertia(const geometry::ChainLink& link) {
  const Eigen::Matrix3d& I = link.inertial.I_C_L;
  const double off = I(0, 1) * I(0, 1) + I(0, 2) * I(0, 2) + I(1, 2) * I(1, 2);
  if (off > 1e-12 * std::max(1e-12, I.squaredNorm()))
    throw geometry::ModelError("link '" + link.name +
                               "': the simulator needs an inertia tensor diagonal in the link frame");
  return btVector3(I(0, 0), I(1, 1), I(2, 2));
}

// Broadphase filter: Bullet's group/mask test plus pairs we exclude. (A multibody link collider
// overrides checkCollideWithOverride and so ignores btCollisionObject::setIgnoreCollisionCheck.)
struct PairFilter : public btOverlapFilterCallback {
  std::set<std::pair<const void*, const void*>> ignored;
  bool needBroadphaseCollision(btBroadphaseProxy* proxy0, btBroadphaseProxy* proxy1) const override {
    const bool groups = (proxy0->m_collisionFilterGroup & proxy1->m_collisionFilterMask) != 0 &&
                        (proxy1->m_collisionFilterGroup & proxy0->m_collisionFilterMask) != 0;
    if (!groups) return false;
    const void* a = proxy0->m_clientObject;
    const void* b = proxy1->m_clientObject;
    return ignored.count({std::min(a, b), std::max(a, b)}) == 0;
  }
  void Ignore(const void* a, const void* b) { ignored.insert({std::min(a, b), std::max(a, b)}); }
};

// A mechanism's end stops. Bullet's own limit adds its row only once the joint has crossed the
// limit, then pushes it back out with a position correction (ERP): a mechanism pressed into its
// stop leaves and re-enters it every ~0.15 s, and each re-entry jolts the grasp (135 N spikes on a
// 60 N limit). These rows exist while the joint is within kSpeculativeGap of a limit or would
// reach it within the step, so nothing bounces; how each stop gives differs:
// - the closed stop (lower) is rigid: the approach speed is limited to what closes the gap exactly,
//   so the mechanism lands on it and rests. It carries the mechanism's resting load (preload,
//   weight) from the first step; a compliant one would have to start pressed in, away from the
//   closed pose the grasp is planned for. A penetration (from elsewhere) is pushed out at the ERP.
// - the open stop (upper), the one a robot drives a mechanism into, is compliant: a rigid one
//   stops the mechanism and the arm holding it within one 1 ms step, and their momentum becomes an
//   impulse (70 N through the grasp for the default drawer arriving at 15 mm/s, a figure of the
//   step size rather than of the world). Real stops give a little (felt, rubber, the carcass):
//   this one is a spring of kOpenStopStiffness_N_per_m at the handle (the robot's 60 N presses it
//   0.12 mm in), damped critically for the mechanism's own inertia at the joint.
// The compliant row is the implicit spring-damper of the end-of-step penetration
// d2 = -(gap - dt u2) (u the closing speed): F = k d2 + c u2, pushing only. With A the row's
// inverse effective inertia the impulse is lambda = (u1 - k gap / (k dt + c)) / (A + gamma),
// gamma = 1 / (dt (k dt + c)): in Bullet's terms a target velocity -k gap / (k dt + c) and a
// constraint force mixing gamma (m_cfm is stored times the row's jacDiagABInv, as
// btSequentialImpulseConstraintSolver stores it). Solved at the end of the step, it is stable for
// any k; as k grows it becomes the rigid row.
class MechanismJointLimit : public btMultiBodyJointLimitConstraint {
 public:
  // The open stop's stiffness at the handle, N/m; a rotating joint's, in N m/rad, is this times the
  // handle radius squared.
  static constexpr double kOpenStopStiffness_N_per_m = 5e5;
  static constexpr double kMinLeverArm_m = 0.05;  // a handle near the axis: not a softer stop
  static constexpr btScalar kSpeculativeGap = 1e-3;  // rad or m

  MechanismJointLimit(btMultiBody* body, int link, const MechanismSpec& spec)
      : btMultiBodyJointLimitConstraint(body, link, spec.lower, spec.upper),
        open_stiffness_(spec.rotates() ? kOpenStopStiffness_N_per_m *
                                             std::pow(std::max(spec.handle_radius_m(), kMinLeverArm_m), 2)
                                       : kOpenStopStiffness_N_per_m) {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    const btScalar q = m_bodyA->getJointPos(m_linkA);
    const btScalar qdot = m_bodyA->getJointVel(m_linkA);
    const btScalar dt = info.m_timeStep;
    const btScalar gap[2] = {q - getLowerBound(), getUpperBound() - q};
    const btScalar closing[2] = {-qdot, qdot};  // speed towards each limit
    for (int row = 0; row < 2; ++row) {
      if (gap[row] > kSpeculativeGap && gap[row] > closing[row] * dt) continue;
      btMultiBodySolverConstraint& c = rows.expandNonInitializing();
      c.m_orgConstraint = this;
      c.m_orgDofIndex = row;
      c.m_multiBodyA = m_bodyA;
      c.m_multiBodyB = m_bodyB;
      const btVector3 zero(0, 0, 0);
      const btScalar rel_vel = fillMultiBodyConstraint(c, data, jacobianA(row), jacobianB(row), zero,
                                                       zero, zero, zero, 0, info, 0, m_maxAppliedImpulse);
      c.m_contactNormal1.setZero();
      c.m_contactNormal2.setZero();
      c.m_relpos1CrossNormal.setZero();
      c.m_relpos2CrossNormal.setZero();
      c.m_rhsPenetration = 0;
      // rel_vel > 0 moves away from this limit.
      if (row == 0 || c.m_jacDiagABInv <= 0) {
        // Rigid: approaching no faster than the gap closes in one step; inside the limit, leaving
        // at the ERP's rate.
        const btScalar target = gap[row] >= 0 ? -gap[row] / dt : -gap[row] * info.m_erp / dt;
        c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
        continue;
      }
      const btScalar inverse_inertia = 1 / c.m_jacDiagABInv;  // A: fillMultiBodyConstraint's 1 / A
      const btScalar damping = 2 * std::sqrt(open_stiffness_ / inverse_inertia);  // critical
      const btScalar k_dt_plus_c = open_stiffness_ * dt + damping;
      const btScalar gamma = 1 / (dt * k_dt_plus_c);
      const btScalar target = -open_stiffness_ * gap[row] / k_dt_plus_c;
      c.m_jacDiagABInv = 1 / (inverse_inertia + gamma);
      c.m_cfm = gamma * c.m_jacDiagABInv;
      c.m_rhs = (target - rel_vel) * c.m_jacDiagABInv;
    }
  }

 private:
  btScalar open_stiffness_;  // N/m or N m/rad at the joint
};

}  // namespace

struct BulletWorld::Impl {
  double dt = 0;
  double time = 0;
  Eigen::Vector3d gravity_W = Eigen::Vector3d::Zero();
  // Declaration order is destruction order reversed: the world goes before what it points to.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  PairFilter pair_filter;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btMultiBody>> bodies;

  // The arm (and its platform, for a mobile robot).
  btMultiBody* arm = nullptr;
  int arm_dofs = 0;
  int arm_link0 = -1;  // Bullet link index of the chain's link 0 (-1: the multibody's base)
  btMultiBodyJointMotor* base_drives[3] = {nullptr, nullptr, nullptr};  // x, y, yaw
  // Chain joint i is Bullet link arm_link0 + 1 + i.
  int ArmJointLink(int i) const { return arm_link0 + 1 + i; }
  int LastArmLink() const { return ArmJointLink(arm_dofs - 1); }

  // The wrist sensor: its payload and the payload COM's last positions (for its acceleration).
  std::optional<geometry::Payload> sensor;
  Eigen::Vector3d sensor_p_WC[3];  // [0] now, [1] one step ago, [2] two steps ago
  int sensor_history = 0;          // valid entries of sensor_p_WC
  WrenchReading wrench;
  std::vector<Eigen::Vector3d> arm_p_LC;  // COM of each link in its URDF frame (base first)
  btVector3 arm_pivot_in_last;            // end-effector point in the last link's COM frame

  struct Mechanism {
    MechanismSpec spec;
    btMultiBody* body = nullptr;
    btVector3 handle_in_link;  // handle point in the moving link's COM frame
  };
  std::vector<Mechanism> mechanisms;

  std::unordered_map<const btCollisionObject*, std::string> names;  // for contact reports

  btMultiBodyPoint2Point* grasp = nullptr;
  int grasped = -1;

  btCollisionShape* Keep(std::unique_ptr<btCollisionShape> shape) {
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  btCollisionShape* MakeShape(const geometry::CollisionShape& part) {
    switch (part.kind) {
      case geometry::CollisionShape::Kind::kBox:
        return Keep(std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(part.box_size_m / 2))));
      case geometry::CollisionShape::Kind::kCylinder:
        return Keep(std::make_unique<btCylinderShapeZ>(
            btVector3(part.radius_m, part.radius_m, part.length_m / 2)));
      case geometry::CollisionShape::Kind::kSphere:
        return Keep(std::make_unique<btSphereShape>(part.radius_m));
    }
    return nullptr;
  }

  // One compound of `parts` (poses X_LS in a frame L) in the collider's frame C, given X_CL.
  btCollisionShape* MakeCompound(const std::vector<geometry::CollisionShape>& parts,
                                 const Eigen::Isometry3d& X_CL) {
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& part : parts) compound->addChildShape(ToBtTransform(X_CL * part.X_LS), MakeShape(part));
    return Keep(std::move(compound));
  }

  btMultiBodyLinkCollider* AddCollider(btMultiBody* body, int link, btCollisionShape* shape,
                                       int group, int mask, double friction, std::string name) {
    colliders.push_back(std::make_unique<btMultiBodyLinkCollider>(body, link));
    btMultiBodyLinkCollider* col = colliders.back().get();
    col->setCollisionShape(shape);
    col->setFriction(friction);
    names[col] = std::move(name);
    world->addCollisionObject(col, group, mask);
    if (link < 0) body->setBaseCollider(col);
    else body->getLink(link).m_collider = col;
    return col;
  }

  void SyncTransforms(btMultiBody* body) {
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_m;
    body->forwardKinematics(scratch_q, scratch_m);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  }

  // The wrench that holds the sensor's payload (Newton's second law for the payload): it carries
  // the grasp force f_WH on to the handle, resists the contacts on the hand, and accelerates and
  // holds up the payload's mass. Contacts count on the whole last link (the hand is most of it).
  void UpdateWrench() {
    const int last = LastArmLink();
    const Eigen::Isometry3d X_WL = ToEigen(btTransform(
        arm->localFrameToWorld(last, btMatrix3x3::getIdentity()), arm->localPosToWorld(last, btVector3(0, 0, 0))));
    // Bullet's link frame is the link's COM frame: shift to the chain link frame L.
    Eigen::Isometry3d X_WLchain = X_WL;
    X_WLchain.translation() -= X_WL.linear() * arm_p_LC.back();
    const Eigen::Isometry3d X_WS = X_WLchain * sensor->X_LS;
    const Eigen::Vector3d p_WS = X_WS.translation();
    const Eigen::Vector3d p_WC = X_WS * sensor->inertial_S.p_LC;
    for (int k = 2; k > 0; --k) sensor_p_WC[k] = sensor_p_WC[k - 1];
    sensor_p_WC[0] = p_WC;
    sensor_history = std::min(sensor_history + 1, 3);
    const Eigen::Vector3d a_WC =
        sensor_history < 3 ? Eigen::Vector3d::Zero()
                           : Eigen::Vector3d((sensor_p_WC[0] - 2 * sensor_p_WC[1] + sensor_p_WC[2]) / (dt * dt));
    const Eigen::Vector3d inertial_W = sensor->inertial_S.mass_kg * (a_WC - gravity_W);
    Eigen::Vector3d f_W = inertial_W;
    Eigen::Vector3d m_W = (p_WC - p_WS).cross(inertial_W);
    if (grasp != nullptr) {
      Eigen::Vector3d impulse;
      for (int i = 0; i < 3; ++i) impulse[i] = grasp->getAppliedImpulse(i);
      const Eigen::Vector3d f_WH = impulse / dt;
      const Eigen::Vector3d p_WE = ToEigen(arm->localPosToWorld(last, arm_pivot_in_last));
      f_W += f_WH;
      m_W += (p_WE - p_WS).cross(f_WH);
    }
    const btCollisionObject* hand = arm->getLinkCollider(last);
    for (int i = 0; hand != nullptr && i < dispatcher->getNumManifolds(); ++i) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
      const bool hand_is_a = manifold->getBody0() == hand;
      if (!hand_is_a && manifold->getBody1() != hand) continue;
      for (int j = 0; j < manifold->getNumContacts(); ++j) {
        const btManifoldPoint& point = manifold->getContactPoint(j);
        const btVector3 impulse_on_a = point.m_normalWorldOnB * point.getAppliedImpulse() +
                                       point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                                       point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
        const Eigen::Vector3d f_on_hand = ToEigen(hand_is_a ? impulse_on_a : -impulse_on_a) / dt;
        const Eigen::Vector3d p_Wk = ToEigen(hand_is_a ? point.getPositionWorldOnA() : point.getPositionWorldOnB());
        f_W -= f_on_hand;
        m_W -= (p_Wk - p_WS).cross(f_on_hand);
      }
    }
    wrench.f_S = X_WS.linear().transpose() * f_W;
    wrench.m_S = X_WS.linear().transpose() * m_W;
  }

  // Adds the chain's joints and links after Bullet link arm_link0 (set by the caller, with the
  // chain's base already set up), its colliders and joint limits, and adds the body to the world.
  void BuildArm(const geometry::KinematicChain& chain, const VectorJ& q0,
                std::unique_ptr<btMultiBody> body) {
    const int n = chain.num_joints();
    const auto& links = chain.links();
    const auto& joints = chain.joints();
    arm_p_LC.clear();
    for (const auto& link : links) arm_p_LC.push_back(link.inertial.p_LC);
    for (int i = 0; i < n; ++i) {
      const geometry::ChainJoint& joint = joints[i];
      const Eigen::Vector3d& c_parent = links[i].inertial.p_LC;
      const Eigen::Vector3d& c_child = links[i + 1].inertial.p_LC;
      const btQuaternion rot_parent_to_this =
          ToBtQuat(Eigen::Matrix3d(joint.X_PJ.linear().transpose()));
      const btVector3 parent_com_to_pivot = ToBt(Eigen::Vector3d(joint.X_PJ.translation() - c_parent));
      const btVector3 pivot_to_com = ToBt(c_child);
      const double mass = links[i + 1].inertial.mass_kg;
      const int link = arm_link0 + 1 + i;
      if (joint.type == geometry::JointType::kRevolute) {
        body->setupRevolute(link, mass, DiagonalInertia(links[i + 1]), link - 1, rot_parent_to_this,
                            ToBt(joint.axis_J), parent_com_to_pivot, pivot_to_com, true);
      } else {
        body->setupPrismatic(link, mass, DiagonalInertia(links[i + 1]), link - 1, rot_parent_to_this,
                             ToBt(joint.axis_J), parent_com_to_pivot, pivot_to_com, true);
      }
    }
    body->finalizeMultiDof();
    Configure(body.get());
    world->addMultiBody(body.get(), kGroupArm, kGroupMechanism | kGroupFurniture);
    for (int i = 0; i < n; ++i) {
      body->setJointPos(arm_link0 + 1 + i, q0[i]);
      body->setJointVel(arm_link0 + 1 + i, 0);
    }
    for (int k = 0; k <= n; ++k) {
      if (links[k].collisions.empty()) continue;
      const Eigen::Isometry3d X_CL(Eigen::Translation3d(-links[k].inertial.p_LC));  // same axes
      AddCollider(body.get(), arm_link0 + k, MakeCompound(links[k].collisions, X_CL), kGroupArm,
                  kGroupMechanism | kGroupFurniture, 0.5, "arm/" + links[k].name);
    }
    for (int i = 0; i < n; ++i) {
      constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
          body.get(), arm_link0 + 1 + i, joints[i].lower, joints[i].upper));
      world->addMultiBodyConstraint(constraints.back().get());
    }
    arm_pivot_in_last = ToBt(Eigen::Vector3d(chain.X_LE().translation() - links[n].inertial.p_LC));
    arm = body.get();
    arm_dofs = n;
    SyncTransforms(arm);
    bodies.push_back(std::move(body));
  }

  void Configure(btMultiBody* body) {
    // Bullet's hidden defaults: link damping 0.04 and a 100 rad/s joint speed clamp.
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setMaxCoordinateVelocity(1e4);
    body->setUseGyroTerm(true);
    body->setHasSelfCollision(false);
    body->setCanSleep(false);
  }
};

BulletWorld::BulletWorld(const Eigen::Vector3d& gravity_W, double time_step_s)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dt = time_step_s;
  m.gravity_W = gravity_W;
  m.config = std::make_unique<btDefaultCollisionConfiguration>();
  m.dispatcher = std::make_unique<btCollisionDispatcher>(m.config.get());
  m.broadphase = std::make_unique<btDbvtBroadphase>();
  m.solver = std::make_unique<btMultiBodyConstraintSolver>();
  m.world = std::make_unique<btMultiBodyDynamicsWorld>(m.dispatcher.get(), m.broadphase.get(),
                                                       m.solver.get(), m.config.get());
  m.world->setGravity(ToBt(gravity_W));
  m.world->getPairCache()->setOverlapFilterCallback(&m.pair_filter);
  btContactSolverInfo& info = m.world->getSolverInfo();
  info.m_numIterations = 10;
  // Deterministic: no randomised constraint order.
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
}

BulletWorld::~BulletWorld() {
  Impl& m = *impl_;
  if (!m.world) return;
  for (auto& c : m.constraints) m.world->removeMultiBodyConstraint(c.get());
  for (auto& c : m.colliders) m.world->removeCollisionObject(c.get());
  for (auto& s : m.statics) m.world->removeCollisionObject(s.get());
  for (auto& b : m.bodies) m.world->removeMultiBody(b.get());
}

void BulletWorld::AddArm(const geometry::KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                         const VectorJ& q0) {
  Impl& m = *impl_;
  const auto& links = chain.links();
  auto body = std::make_unique<btMultiBody>(chain.num_joints(), links[0].inertial.mass_kg,
                                            DiagonalInertia(links[0]), /*fixedBase=*/true,
                                            /*canSleep=*/false);
  Eigen::Isometry3d X_WBc = X_WB;  // base COM frame
  X_WBc.translation() += X_WB.linear() * links[0].inertial.p_LC;
  body->setBaseWorldTransform(ToBtTransform(X_WBc));
  m.arm_link0 = -1;  // the arm's base is the multibody's base
  m.BuildArm(chain, q0, std::move(body));
}

void BulletWorld::AddMobileArm(const geometry::KinematicChain& chain,
                               const geometry::PlatformModel& platform, const MobileBaseSpec& base,
                               const VectorJ& q0) {
  Impl& m = *impl_;
  const auto& links = chain.links();
  // A fixed massless root at the world origin, two carriages (x, y in W) and the platform (yaw
  // about P's z), then the arm's base link fixed to the platform at X_PA and the arm's joints.
  // Light carriages: the platform's mass is what the drives move.
  constexpr double kCarriageMass_kg = 1.0;
  const btVector3 carriage_inertia(0.01, 0.01, 0.01);
  auto body = std::make_unique<btMultiBody>(3 + 1 + chain.num_joints(), 0.0, btVector3(0, 0, 0),
                                            /*fixedBase=*/true, /*canSleep=*/false);
  body->setBaseWorldTransform(btTransform::getIdentity());
  const btQuaternion none = btQuaternion::getIdentity();
  body->setupPrismatic(0, kCarriageMass_kg, carriage_inertia, -1, none, btVector3(1, 0, 0),
                       btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  body->setupPrismatic(1, kCarriageMass_kg, carriage_inertia, 0, none, btVector3(0, 1, 0),
                       btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  const geometry::ChainLink platform_link{platform.name, platform.inertial, platform.shapes};
  const Eigen::Vector3d& p_PC = platform.inertial.p_LC;
  body->setupRevolute(2, platform.inertial.mass_kg, DiagonalInertia(platform_link), 1, none,
                      btVector3(0, 0, 1), btVector3(0, 0, 0), ToBt(p_PC), true);
  const Eigen::Isometry3d& X_PA = platform.X_PA;
  body->setupFixed(3, links[0].inertial.mass_kg, DiagonalInertia(links[0]), 2,
                   ToBtQuat(Eigen::Matrix3d(X_PA.linear().transpose())),
                   ToBt(Eigen::Vector3d(X_PA.translation() - p_PC)), ToBt(links[0].inertial.p_LC),
                   true);
  m.arm_link0 = 3;
  btMultiBody* raw = body.get();
  m.BuildArm(chain, q0, std::move(body));

  const Eigen::Vector3d p_WP = base.X_WP.translation();
  const Eigen::Vector3d x_W = base.X_WP.linear().col(0);
  raw->setJointPos(0, p_WP.x());
  raw->setJointPos(1, p_WP.y());
  raw->setJointPos(2, std::atan2(x_W.y(), x_W.x()));
  for (int axis = 0; axis < 3; ++axis) raw->setJointVel(axis, 0);
  if (!platform.shapes.empty()) {
    const Eigen::Isometry3d X_CP(Eigen::Translation3d(-p_PC));
    m.AddCollider(raw, 2, m.MakeCompound(platform.shapes, X_CP), kGroupArm,
                  kGroupMechanism | kGroupFurniture, 0.5, "base/" + platform.name);
  }
  // Bullet solves a joint motor only in the island of its link's own collider: the carriages get
  // a small one that collides with nothing.
  for (int carriage = 0; carriage < 2; ++carriage) {
    geometry::CollisionShape point;
    point.kind = geometry::CollisionShape::Kind::kSphere;
    point.radius_m = 0.01;
    m.AddCollider(raw, carriage, m.MakeShape(point), 0, 0, 0.0,
                  "base/" + platform.name + (carriage == 0 ? "/x_drive" : "/y_drive"));
  }
  const double max_impulse[3] = {base.max_force_N * m.dt, base.max_force_N * m.dt,
                                 base.max_torque_Nm * m.dt};
  for (int axis = 0; axis < 3; ++axis) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(raw, axis, 0.0, max_impulse[axis]);
    m.base_drives[axis] = motor.get();
    m.world->addMultiBodyConstraint(motor.get());
    m.constraints.push_back(std::move(motor));
  }
  m.SyncTransforms(raw);
}

void BulletWorld::AddWristSensor(const geometry::Payload& payload) {
  Impl& m = *impl_;
  m.sensor = payload;
  m.sensor_history = 0;
}

int BulletWorld::AddMechanism(const MechanismSpec& spec) {
  Impl& m = *impl_;
  // A fixed, massless base at the world origin and one moving link. Bullet puts a link's frame at
  // its centre of mass with a diagonal inertia: the principal frame P of the body's inertia,
  // right-handed. Shapes, handle and axis are re-expressed in P.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(spec.inertial.I_C_L);
  Eigen::Isometry3d X_MP = Eigen::Isometry3d::Identity();
  X_MP.linear() = principal.eigenvectors();
  if (X_MP.linear().determinant() < 0) X_MP.linear().col(2) *= -1.0;
  X_MP.translation() = spec.inertial.p_LC;
  const Eigen::Isometry3d X_WP = spec.X_WM * X_MP;
  const Eigen::Matrix3d R_PW = X_WP.linear().transpose();
  const Eigen::Vector3d p_WP = X_WP.translation();
  const btVector3 inertia = ToBt(Eigen::Vector3d(principal.eigenvalues()));
  const double mass = spec.inertial.mass_kg;

  auto body = std::make_unique<btMultiBody>(1, 0.0, btVector3(0, 0, 0), true, false);
  body->setBaseWorldTransform(btTransform::getIdentity());
  const btQuaternion rot_world_to_link = ToBtQuat(R_PW);
  const btVector3 axis_P = ToBt(Eigen::Vector3d(R_PW * spec.axis_W));
  if (spec.rotates()) {
    body->setupRevolute(0, mass, inertia, -1, rot_world_to_link, axis_P, ToBt(spec.p_WA),
                        ToBt(Eigen::Vector3d(R_PW * (p_WP - spec.p_WA))), true);
  } else {
    body->setupPrismatic(0, mass, inertia, -1, rot_world_to_link, axis_P, ToBt(p_WP),
                         btVector3(0, 0, 0), true);
  }
  body->finalizeMultiDof();
  m.Configure(body.get());
  // A mechanism nobody holds sleeps once it has rested for a while (Bullet's island manager wakes
  // it on contact); Grasp() keeps the held one awake. Idle doors then cost no solver work (the
  // kitchen's door episode: 24x -> 37x real time). Rest means under 1e-3 rad/s or m/s for Bullet's
  // 2 s: its default threshold froze a slowly settling spring door 3 mrad short of equilibrium.
  body->setCanSleep(true);
  body->setSleepThreshold(1e-3);
  m.world->addMultiBody(body.get(), kGroupMechanism, kGroupArm);
  body->setJointPos(0, 0);
  body->setJointVel(0, 0);
  std::vector<geometry::CollisionShape> parts = spec.shapes;
  if (spec.handle_shape) parts.push_back(*spec.handle_shape);
  m.AddCollider(body.get(), 0, m.MakeCompound(parts, X_MP.inverse()), kGroupMechanism, kGroupArm, 0.5,
                "mechanism/" + spec.name);

  if (spec.type != MechanismSpec::Type::kContinuous) {  // a crank turns without end
    m.constraints.push_back(
        std::make_unique<MechanismJointLimit>(body.get(), 0, spec));
    m.world->addMultiBodyConstraint(m.constraints.back().get());
  }
  if (spec.friction > 0) {
    // Coulomb friction: a velocity motor towards zero speed whose impulse is bounded by the
    // friction force times the step (Bullet ignores the URDF-style joint friction fields).
    m.constraints.push_back(
        std::make_unique<btMultiBodyJointMotor>(body.get(), 0, 0.0, spec.friction * m.dt));
    m.world->addMultiBodyConstraint(m.constraints.back().get());
  }
  Impl::Mechanism mech;
  mech.spec = spec;
  mech.body = body.get();
  mech.handle_in_link = ToBt(Eigen::Vector3d(R_PW * (spec.p_WH - p_WP)));
  m.SyncTransforms(body.get());
  m.bodies.push_back(std::move(body));
  m.mechanisms.push_back(mech);
  return static_cast<int>(m.mechanisms.size()) - 1;
}

void BulletWorld::AddFurniture(const FurnitureSpec& spec) {
  Impl& m = *impl_;
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(m.MakeShape(spec.shape));
  object->setWorldTransform(ToBtTransform(spec.X_WF * spec.shape.X_LS));
  object->setFriction(0.5);
  m.world->addCollisionObject(object.get(), kGroupFurniture, kGroupArm);
  m.names[object.get()] = "furniture/" + spec.name;
  m.statics.push_back(std::move(object));
}

void BulletWorld::Grasp(int mechanism_index) {
  Impl& m = *impl_;
  Impl::Mechanism& mech = m.mechanisms.at(mechanism_index);
  const int last = m.LastArmLink();
  auto p2p = std::make_unique<btMultiBodyPoint2Point>(m.arm, last, mech.body, 0, m.arm_pivot_in_last,
                                                      mech.handle_in_link);
  p2p->setMaxAppliedImpulse(1e9);
  m.grasp = p2p.get();
  m.grasped = mechanism_index;
  mech.body->setCanSleep(false);
  mech.body->wakeUp();
  m.world->addMultiBodyConstraint(p2p.get());
  m.constraints.push_back(std::move(p2p));
  // The hand holds the handle: its last two links would otherwise touch the body it grasps.
  OpenHandAround(mechanism_index);
}

void BulletWorld::OpenHandAround(int mechanism_index) {
  Impl& m = *impl_;
  Impl::Mechanism& mech = m.mechanisms.at(mechanism_index);
  const int last = m.LastArmLink();
  // The broadphase pairs overlapping objects as soon as they are added (btDbvtBroadphase::
  // createProxy), before the filter knew of this pair, so a pair already made is removed too.
  btCollisionObject* target = mech.body->getLinkCollider(0);
  for (int link = std::max(m.arm_link0 + 1, last - 1); link <= last; ++link) {
    btMultiBodyLinkCollider* hand = m.arm->getLinkCollider(link);
    if (hand == nullptr || target == nullptr) continue;
    m.pair_filter.Ignore(hand, target);
    m.world->getPairCache()->removeOverlappingPair(hand->getBroadphaseHandle(),
                                                   target->getBroadphaseHandle(), m.dispatcher.get());
  }
}

void BulletWorld::ReleaseGrasp() {
  Impl& m = *impl_;
  if (m.grasp == nullptr) return;
  m.world->removeMultiBodyConstraint(m.grasp);
  for (auto it = m.constraints.begin(); it != m.constraints.end(); ++it) {
    if (it->get() != m.grasp) continue;
    m.constraints.erase(it);
    break;
  }
  m.grasp = nullptr;
}

bool BulletWorld::grasping() const { return impl_->grasp != nullptr; }

void BulletWorld::SetArmTorques(const VectorJ& tau_Nm) {
  Impl& m = *impl_;
  for (int i = 0; i < m.arm_dofs; ++i) m.arm->addJointTorque(m.ArmJointLink(i), tau_Nm[i]);
}

void BulletWorld::Step() {
  Impl& m = *impl_;
  // Mechanism springs and viscous damping are joint torques added each step.
  for (auto& mech : m.mechanisms) {
    const double q = mech.body->getJointPos(0);
    const double qdot = mech.body->getJointVel(0);
    double tau = -mech.spec.damping * qdot;
    tau -= mech.spec.spring_preload + mech.spec.spring_stiffness * q;
    mech.body->addJointTorque(0, tau);
  }
  // maxSubSteps = 0: one internal step of exactly dt (the default would take 1/60 s steps).
  m.world->stepSimulation(m.dt, 0);
  m.time += m.dt;
  if (m.sensor) m.UpdateWrench();
}

void BulletWorld::SetBaseVelocity(const Eigen::Vector3d& velocity_W) {
  Impl& m = *impl_;
  for (int axis = 0; axis < 3; ++axis)
    if (m.base_drives[axis] != nullptr) m.base_drives[axis]->setVelocityTarget(velocity_W[axis]);
}

WrenchReading BulletWorld::ReadWrench() const { return impl_->wrench; }

BaseReading BulletWorld::ReadBase() const {
  const Impl& m = *impl_;
  BaseReading r;
  if (m.base_drives[0] == nullptr) return r;
  for (int axis = 0; axis < 3; ++axis) {
    r.pose_W[axis] = m.arm->getJointPos(axis);
    r.velocity_W[axis] = m.arm->getJointVel(axis);
  }
  return r;
}

Eigen::Isometry3d BulletWorld::PlatformPose() const {
  return geometry::PlatformPoseFromPlanar(ReadBase().pose_W);
}

double BulletWorld::time_s() const { return impl_->time; }
double BulletWorld::time_step_s() const { return impl_->dt; }

ArmReading BulletWorld::ReadArm() const {
  const Impl& m = *impl_;
  ArmReading r;
  r.q.resize(m.arm_dofs);
  r.qdot.resize(m.arm_dofs);
  for (int i = 0; i < m.arm_dofs; ++i) {
    r.q[i] = m.arm->getJointPos(m.ArmJointLink(i));
    r.qdot[i] = m.arm->getJointVel(m.ArmJointLink(i));
  }
  return r;
}

MechanismState BulletWorld::ReadMechanism(int index) const {
  const Impl::Mechanism& mech = impl_->mechanisms.at(index);
  MechanismState s;
  s.q = mech.body->getJointPos(0);
  s.qdot = mech.body->getJointVel(0);
  s.p_WH = ToEigen(mech.body->localPosToWorld(0, mech.handle_in_link));
  if (mech.spec.rotates()) {
    const Eigen::Vector3d r = s.p_WH - mech.spec.p_WA;
    const Eigen::Vector3d t = mech.spec.axis_W.cross(r);
    s.tangent_W = t.norm() > 1e-12 ? Eigen::Vector3d(t.normalized()) : mech.spec.axis_W;
  } else {
    s.tangent_W = mech.spec.axis_W;
  }
  return s;
}

Eigen::Vector3d BulletWorld::GraspForce_W() const {
  const Impl& m = *impl_;
  if (m.grasp == nullptr) return Eigen::Vector3d::Zero();
  Eigen::Vector3d impulse;
  for (int i = 0; i < 3; ++i) impulse[i] = m.grasp->getAppliedImpulse(i);
  // Bullet's rows push body A (the arm) along -e_i; the robot pushes the handle the other way.
  return impulse / m.dt;
}

double BulletWorld::GraspError_m() const {
  const Impl& m = *impl_;
  if (m.grasp == nullptr) return 0;
  const Impl::Mechanism& mech = m.mechanisms.at(m.grasped);
  const btVector3 p_hand = m.arm->localPosToWorld(m.LastArmLink(), m.arm_pivot_in_last);
  const btVector3 p_handle = mech.body->localPosToWorld(0, mech.handle_in_link);
  return (p_hand - p_handle).length();
}

std::vector<ContactReport> BulletWorld::Contacts() const {
  const Impl& m = *impl_;
  std::vector<ContactReport> reports;
  btDispatcher* dispatcher = m.world->getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    double force = 0;
    int touching = 0;
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& point = manifold->getContactPoint(j);
      if (point.getDistance() > 0) continue;
      ++touching;
      force += point.getAppliedImpulse() / m.dt;
    }
    if (touching == 0) continue;
    const auto name = [&](const btCollisionObject* object) {
      const auto it = m.names.find(object);
      return it == m.names.end() ? std::string("?") : it->second;
    };
    reports.push_back({name(manifold->getBody0()), name(manifold->getBody1()), force});
  }
  return reports;
}

Eigen::Isometry3d BulletWorld::ArmLinkPose(int index) const {
  const Impl& m = *impl_;
  btTransform X_WC;
  const int link = m.arm_link0 + index;
  if (link < 0) {
    X_WC = m.arm->getBaseWorldTransform();
  } else {
    const btVector3 origin = m.arm->localPosToWorld(link, btVector3(0, 0, 0));
    const btMatrix3x3 R = m.arm->localFrameToWorld(link, btMatrix3x3::getIdentity());
    X_WC = btTransform(R, origin);
  }
  Eigen::Isometry3d X = ToEigen(X_WC);
  X.translation() -= X.linear() * m.arm_p_LC.at(index);
  return X;
}

}  // namespace ajar::physics
