// BulletWorld::Impl's building blocks: shapes, colliders, the arm's multibody, the wrist sensor.
#include "bullet_world_impl.h"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include <algorithm>

#include "bullet_convert.h"

namespace ajar::physics {
namespace {
constexpr double kConvexHullMargin_m = 0.001;
}  // namespace

using internal::PrincipalFrame;
using internal::kGroupArm;
using internal::kGroupFurniture;
using internal::kGroupMechanism;
using internal::ToBt;
using internal::ToBtQuat;
using internal::ToBtTransform;
using internal::ToEigen;

btCollisionShape* BulletWorld::Impl::Keep(std::unique_ptr<btCollisionShape> shape) {
  shapes.push_back(std::move(shape));
  return shapes.back().get();
}

btCollisionShape* BulletWorld::Impl::MakeShape(const geometry::CollisionShape& part) {
  switch (part.kind) {
    case geometry::CollisionShape::Kind::kBox:
      return Keep(std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(part.box_size_m / 2))));
    case geometry::CollisionShape::Kind::kCylinder:
      return Keep(std::make_unique<btCylinderShapeZ>(
          btVector3(part.radius_m, part.radius_m, part.length_m / 2)));
    case geometry::CollisionShape::Kind::kSphere:
      return Keep(std::make_unique<btSphereShape>(part.radius_m));
    case geometry::CollisionShape::Kind::kConvex: {
      // The same hull as the robot's FCL model. Bullet rounds a hull by its margin outwards (a
      // box keeps its margin inside): 1 mm, not the default 4 cm, so contact starts within 1 mm
      // of where FCL puts the surface.
      auto hull = std::make_unique<btConvexHullShape>();
      if (part.hull)
        for (const Eigen::Vector3d& v : part.hull->vertices) hull->addPoint(ToBt(v), false);
      hull->recalcLocalAabb();
      hull->setMargin(kConvexHullMargin_m);
      return Keep(std::move(hull));
    }
  }
  return nullptr;
}

btCollisionShape* BulletWorld::Impl::MakeCompound(
    const std::vector<geometry::CollisionShape>& parts, const Eigen::Isometry3d& X_CL) {
  auto compound = std::make_unique<btCompoundShape>();
  for (const auto& part : parts)
    compound->addChildShape(ToBtTransform(X_CL * part.X_LS), MakeShape(part));
  return Keep(std::move(compound));
}

btMultiBodyLinkCollider* BulletWorld::Impl::AddCollider(btMultiBody* body, int link,
                                                        btCollisionShape* shape, int group,
                                                        int mask, double friction,
                                                        std::string name) {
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

void BulletWorld::Impl::SyncTransforms(btMultiBody* body) {
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body->forwardKinematics(scratch_q, scratch_m);
  body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

void BulletWorld::Impl::UpdateWrench() {
  const int last = LastArmLink();
  const Eigen::Isometry3d X_WL =
      ToEigen(btTransform(arm->localFrameToWorld(last, btMatrix3x3::getIdentity()),
                          arm->localPosToWorld(last, btVector3(0, 0, 0))));
  // Bullet's link frame is the link's principal frame B: back to the chain link frame L.
  const Eigen::Isometry3d X_WLchain = X_WL * arm_X_LB.back().inverse();
  const Eigen::Isometry3d X_WS = X_WLchain * sensor->X_LS;
  const Eigen::Vector3d p_WS = X_WS.translation();
  const Eigen::Vector3d p_WC = X_WS * sensor->inertial_S.p_LC;
  for (int k = 2; k > 0; --k) sensor_p_WC[k] = sensor_p_WC[k - 1];
  sensor_p_WC[0] = p_WC;
  sensor_history = std::min(sensor_history + 1, 3);
  const Eigen::Vector3d a_WC =
      sensor_history < 3
          ? Eigen::Vector3d::Zero()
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
      const Eigen::Vector3d p_Wk =
          ToEigen(hand_is_a ? point.getPositionWorldOnA() : point.getPositionWorldOnB());
      f_W -= f_on_hand;
      m_W -= (p_Wk - p_WS).cross(f_on_hand);
    }
  }
  wrench.f_S = X_WS.linear().transpose() * f_W;
  wrench.m_S = X_WS.linear().transpose() * m_W;
}

void BulletWorld::Impl::BuildArm(const geometry::KinematicChain& chain, const VectorJ& q0,
                                 std::unique_ptr<btMultiBody> body) {
  const int n = chain.num_joints();
  const auto& links = chain.links();
  const auto& joints = chain.joints();
  arm_X_LB.clear();
  std::vector<btVector3> inertia;
  for (const auto& link : links) {
    const internal::BulletLinkFrame frame = PrincipalFrame(link.inertial);
    arm_X_LB.push_back(frame.X_LB);
    inertia.push_back(frame.inertia);
  }
  for (int i = 0; i < n; ++i) {
    const geometry::ChainJoint& joint = joints[i];
    // Parent's frame B_p and this link's B_c: each its chain link's frame turned by R_LB.
    const Eigen::Matrix3d& R_LBp = arm_X_LB[i].linear();
    const Eigen::Matrix3d& R_LBc = arm_X_LB[i + 1].linear();
    const btQuaternion rot_parent_to_this =
        ToBtQuat(Eigen::Matrix3d(R_LBc.transpose() * joint.X_PJ.linear().transpose() * R_LBp));
    const btVector3 parent_com_to_pivot = ToBt(Eigen::Vector3d(
        R_LBp.transpose() * (joint.X_PJ.translation() - links[i].inertial.p_LC)));
    const btVector3 pivot_to_com =
        ToBt(Eigen::Vector3d(R_LBc.transpose() * links[i + 1].inertial.p_LC));
    const btVector3 axis = ToBt(Eigen::Vector3d(R_LBc.transpose() * joint.axis_J));
    const double mass = links[i + 1].inertial.mass_kg;
    const int link = arm_link0 + 1 + i;
    if (joint.type == geometry::JointType::kRevolute) {
      body->setupRevolute(link, mass, inertia[i + 1], link - 1, rot_parent_to_this, axis,
                          parent_com_to_pivot, pivot_to_com, true);
    } else {
      body->setupPrismatic(link, mass, inertia[i + 1], link - 1, rot_parent_to_this, axis,
                           parent_com_to_pivot, pivot_to_com, true);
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
    AddCollider(body.get(), arm_link0 + k, MakeCompound(links[k].collisions, arm_X_LB[k].inverse()),
                kGroupArm, kGroupMechanism | kGroupFurniture, 0.5, "arm/" + links[k].name);
  }
  for (int i = 0; i < n; ++i) {
    constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
        body.get(), arm_link0 + 1 + i, joints[i].lower, joints[i].upper));
    world->addMultiBodyConstraint(constraints.back().get());
  }
  arm_pivot_in_last = ToBt(Eigen::Vector3d(arm_X_LB[n].inverse() * chain.X_LE().translation()));
  arm = body.get();
  arm_dofs = n;
  SyncTransforms(arm);
  bodies.push_back(std::move(body));
  // The island lists' room, grown with empty manifolds of a moving link's collider.
  for (int k = 1; k <= n; ++k) {
    if (const btCollisionObject* moving = arm->getLinkCollider(arm_link0 + k)) {
      world->ReserveIslands(dispatcher.get(), moving, kPool);
      break;
    }
  }
  Reserve();
}

void BulletWorld::Impl::Reserve() {
  int max_body_dofs = 0, delta_velocities = 0, max_links = 0, rows = 0;
  for (int i = 0; i < world->getNumMultibodies(); ++i) {
    const btMultiBody* body = world->getMultiBody(i);
    max_body_dofs = std::max(max_body_dofs, body->getNumDofs() + 6);
    delta_velocities += body->getNumDofs() + 6;
    max_links = std::max(max_links, body->getNumLinks());
  }
  for (int i = 0; i < world->getNumMultiBodyConstraints(); ++i)
    rows += world->getMultiBodyConstraint(i)->getNumRows();
  solver->Reserve(internal::kContactPointsPerManifold * kPool, rows, max_body_dofs,
                  delta_velocities, max_links);
}

void BulletWorld::Impl::Configure(btMultiBody* body) {
  // Bullet's hidden defaults: link damping 0.04 and a 100 rad/s joint speed clamp.
  body->setLinearDamping(0);
  body->setAngularDamping(0);
  body->setMaxCoordinateVelocity(1e4);
  body->setUseGyroTerm(true);
  body->setHasSelfCollision(false);
  body->setCanSleep(false);
}

}  // namespace ajar::physics
