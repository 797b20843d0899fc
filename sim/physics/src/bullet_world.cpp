#include "ajar/physics/bullet_world.h"

#include <cmath>
#include <optional>
#include <vector>

#include "bullet_convert.h"
#include "bullet_world_impl.h"
#include "mechanism_joint_limit.h"

namespace ajar::physics {

using config::FurnitureSpec;
using config::MechanismSpec;
using internal::PrincipalFrame;
using internal::kGroupArm;
using internal::kGroupFurniture;
using internal::kGroupMechanism;
using internal::MechanismJointLimit;
using internal::ToBt;
using internal::ToBtQuat;
using internal::ToBtTransform;
using internal::ToEigen;
using robot::MobileBaseSpec;

namespace {

// The generalized load on a mechanism at q = 0 along +q (N or N m): its weight and spring preload.
double LoadAtZero(const MechanismSpec& spec, const Eigen::Vector3d& gravity_W) {
  const Eigen::Vector3d weight_W = spec.inertial.mass_kg * gravity_W;
  const Eigen::Vector3d p_WC = spec.X_WM * spec.inertial.p_LC;
  const double gravity = spec.rotates() ? spec.axis_W.dot((p_WC - spec.p_WA).cross(weight_W))
                                        : spec.axis_W.dot(weight_W);
  return gravity - spec.spring_preload;
}

// Whether a mechanism left alone in its closed pose stays there: the joint force of gravity and
// the spring's preload (N m or N, opening positive) is held by static friction, or pushes it into
// a stop it sits on.
bool RestsWhenClosed(const MechanismSpec& spec, const Eigen::Vector3d& gravity_W) {
  const double load = LoadAtZero(spec, gravity_W);
  if (std::abs(load) < spec.friction || load == 0) return true;
  return (load < 0 && spec.lower == 0) || (load > 0 && spec.upper == 0);
}

}  // namespace

BulletWorld::BulletWorld(const Eigen::Vector3d& gravity_W, double time_step_s,
                         int solver_iterations)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dt = time_step_s;
  m.gravity_W = gravity_W;
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = Impl::kPool;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = Impl::kPool;
  m.config = std::make_unique<btDefaultCollisionConfiguration>(pools);
  m.dispatcher = std::make_unique<internal::ArmDispatcher>(m.config.get(), Impl::kPool);
  m.broadphase = std::make_unique<btDbvtBroadphase>();
  m.solver = std::make_unique<internal::PreallocatedSolver>();
  m.world = std::make_unique<internal::PreallocatedWorld>(m.dispatcher.get(), m.broadphase.get(),
                                                          m.solver.get(), m.config.get());
  m.world->setGravity(ToBt(gravity_W));
  m.world->getPairCache()->setOverlapFilterCallback(&m.pair_filter);
  btContactSolverInfo& info = m.world->getSolverInfo();
  info.m_numIterations = solver_iterations;
  // Deterministic: no randomised constraint order.
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  m.contacts.reserve(Impl::kPool);  // a report per manifold at most
}

BulletWorld::~BulletWorld() {
  Impl& m = *impl_;
  if (!m.world) return;
  m.dispatcher->self().Clear(m.dispatcher.get());
  for (auto& c : m.constraints) m.world->removeMultiBodyConstraint(c.get());
  for (auto& c : m.colliders) m.world->removeCollisionObject(c.get());
  for (auto& s : m.statics) m.world->removeCollisionObject(s.get());
  for (auto& b : m.bodies) m.world->removeMultiBody(b.get());
}

void BulletWorld::AddArm(const geometry::KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                         const VectorJ& q0) {
  Impl& m = *impl_;
  const auto& links = chain.links();
  const internal::BulletLinkFrame base = PrincipalFrame(links[0].inertial);
  auto body = std::make_unique<btMultiBody>(chain.num_joints(), links[0].inertial.mass_kg,
                                            base.inertia, /*fixedBase=*/true, /*canSleep=*/false);
  body->setBaseWorldTransform(ToBtTransform(X_WB * base.X_LB));  // the base link's frame B
  m.arm_link0 = -1;  // the arm's base is the multibody's base
  m.BuildArm(chain, q0, std::move(body));
}

void BulletWorld::SetArmSelfCollision(const geometry::KinematicChain& chain,
                                      const geometry::SelfCollisionFilter& filter) {
  Impl& m = *impl_;
  internal::ArmSelfCollision& self = m.dispatcher->self();
  self.Clear(m.dispatcher.get());
  // Bullet's link colliders collide with their own multibody's only with this set (and then with
  // every link, parent or not: the filter decides which pairs meet).
  m.arm->setHasSelfCollision(true);
  const auto collider = [&](int k) -> const btCollisionObject* {
    const int link = m.arm_link0 + k;
    return link < 0 ? m.arm->getBaseCollider() : m.arm->getLink(link).m_collider;
  };
  for (const auto& [i, j] : filter.CheckedPairs(chain)) {
    const btCollisionObject* a = collider(i);
    const btCollisionObject* b = collider(j);
    if (a != nullptr && b != nullptr) self.AddPair(a, b, m.dispatcher->getDispatcherFlags());
  }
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
  // The platform's and the arm base's Bullet frames: their principal frames (bullet_convert.h).
  const internal::BulletLinkFrame platform_frame = PrincipalFrame(platform.inertial);
  const internal::BulletLinkFrame base_frame = PrincipalFrame(links[0].inertial);
  const Eigen::Matrix3d& R_PB = platform_frame.X_LB.linear();
  const Eigen::Matrix3d& R_AB = base_frame.X_LB.linear();
  const Eigen::Vector3d& p_PC = platform.inertial.p_LC;
  body->setupRevolute(2, platform.inertial.mass_kg, platform_frame.inertia, 1,
                      ToBtQuat(Eigen::Matrix3d(R_PB.transpose())),
                      ToBt(Eigen::Vector3d(R_PB.transpose() * Eigen::Vector3d::UnitZ())),
                      btVector3(0, 0, 0), ToBt(Eigen::Vector3d(R_PB.transpose() * p_PC)), true);
  const Eigen::Isometry3d& X_PA = platform.X_PA;
  body->setupFixed(3, links[0].inertial.mass_kg, base_frame.inertia, 2,
                   ToBtQuat(Eigen::Matrix3d(R_AB.transpose() * X_PA.linear().transpose() * R_PB)),
                   ToBt(Eigen::Vector3d(R_PB.transpose() * (X_PA.translation() - p_PC))),
                   ToBt(Eigen::Vector3d(R_AB.transpose() * links[0].inertial.p_LC)), true);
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
    m.AddCollider(raw, 2, m.MakeCompound(platform.shapes, platform_frame.X_LB.inverse()), kGroupArm,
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
  m.Reserve();  // the drives' rows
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
  const internal::BulletLinkFrame principal = internal::EigenFrame(spec.inertial);
  const Eigen::Isometry3d& X_MP = principal.X_LB;
  const Eigen::Isometry3d X_WP = spec.X_WM * X_MP;
  const Eigen::Matrix3d R_PW = X_WP.linear().transpose();
  const Eigen::Vector3d p_WP = X_WP.translation();
  const btVector3 inertia = principal.inertia;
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
  btMultiBodyLinkCollider* collider =
      m.AddCollider(body.get(), 0, m.MakeCompound(parts, X_MP.inverse()), kGroupMechanism,
                    kGroupArm, 0.5, "mechanism/" + spec.name);
  // One its own loads hold closed sleeps from the start rather than after Bullet's 2 s at rest:
  // a kitchen's idle mechanisms cost 20% of the door episode's instructions in those 2 s.
  // Anything that touches it (its bounding box overlapping the arm's puts it in the arm's island)
  // or a grasp wakes it.
  if (RestsWhenClosed(spec, m.gravity_W)) {
    body->goToSleep();
    collider->setActivationState(ISLAND_SLEEPING);
  }

  if (spec.type != MechanismSpec::Type::kContinuous) {  // a crank turns without end
    m.constraints.push_back(std::make_unique<MechanismJointLimit>(body.get(), 0, spec,
                                                                  LoadAtZero(spec, m.gravity_W)));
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
  m.Reserve();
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
  auto p2p = std::make_unique<btMultiBodyPoint2Point>(m.arm, last, mech.body, 0,
                                                      m.arm_pivot_in_last, mech.handle_in_link);
  p2p->setMaxAppliedImpulse(1e9);
  m.grasp = p2p.get();
  m.grasped = mechanism_index;
  mech.body->setCanSleep(false);
  mech.body->wakeUp();
  mech.body->getLinkCollider(0)->setActivationState(ACTIVE_TAG);
  m.world->addMultiBodyConstraint(p2p.get());
  m.constraints.push_back(std::move(p2p));
  m.Reserve();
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
    m.world->getPairCache()->removeOverlappingPair(
        hand->getBroadphaseHandle(), target->getBroadphaseHandle(), m.dispatcher.get());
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

const std::vector<ContactReport>& BulletWorld::Contacts() const {
  const Impl& m = *impl_;
  std::vector<ContactReport>& reports = m.contacts;
  reports.clear();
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
    const auto name = [&](const btCollisionObject* object) -> std::string_view {
      const auto it = m.names.find(object);
      return it == m.names.end() ? std::string_view("?") : std::string_view(it->second);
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
  return ToEigen(X_WC) * m.arm_X_LB.at(static_cast<std::size_t>(index)).inverse();
}

}  // namespace ajar::physics

