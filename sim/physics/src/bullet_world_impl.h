#pragma once
// BulletWorld's state (private to sim/physics/src): every Bullet object of the scene, owned here.
#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ajar/physics/bullet_world.h"
#include "arm_self_collision.h"
#include "preallocated_bullet.h"

namespace ajar::physics {
namespace internal {

// Broadphase filter: Bullet's group/mask test plus pairs we exclude. (A multibody link collider
// overrides checkCollideWithOverride and so ignores btCollisionObject::setIgnoreCollisionCheck.)
// The arm's own links never meet here (kGroupArm is not in their masks): ArmSelfCollision pairs
// them (arm_self_collision.h).
struct PairFilter : public btOverlapFilterCallback {
  std::set<std::pair<const void*, const void*>> ignored;
  bool needBroadphaseCollision(btBroadphaseProxy* proxy0,
                               btBroadphaseProxy* proxy1) const override {
    const bool groups = (proxy0->m_collisionFilterGroup & proxy1->m_collisionFilterMask) != 0 &&
                        (proxy1->m_collisionFilterGroup & proxy0->m_collisionFilterMask) != 0;
    if (!groups) return false;
    const void* a = proxy0->m_clientObject;
    const void* b = proxy1->m_clientObject;
    return ignored.count({std::min(a, b), std::max(a, b)}) == 0;
  }
  void Ignore(const void* a, const void* b) { ignored.insert({std::min(a, b), std::max(a, b)}); }
};

}  // namespace internal

struct BulletWorld::Impl {
  // Bullet's default pools hold 4096 contact manifolds and 4096 pair algorithms, and setting them
  // up was a tenth of a short episode's set-up. 512 cover every arm link against 60 objects at
  // once; past that Bullet takes more from the heap. The solver and the island lists have room
  // for as many manifolds (Reserve).
  static constexpr int kPool = 512;
  double dt = 0;
  double time = 0;
  Eigen::Vector3d gravity_W = Eigen::Vector3d::Zero();
  // Declaration order is destruction order reversed: the world goes before what it points to.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<internal::ArmDispatcher> dispatcher;  // the arm's own pairs too
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<internal::PreallocatedSolver> solver;
  std::unique_ptr<internal::PreallocatedWorld> world;
  internal::PairFilter pair_filter;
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
  std::vector<Eigen::Isometry3d> arm_X_LB;  // each link's Bullet frame B in its chain frame L
  btVector3 arm_pivot_in_last;              // end-effector point in the last link's frame B

  struct Mechanism {
    config::MechanismSpec spec;
    btMultiBody* body = nullptr;
    btVector3 handle_in_link;  // handle point in the moving link's COM frame
  };
  std::vector<Mechanism> mechanisms;

  std::unordered_map<const btCollisionObject*, std::string> names;  // for contact reports
  mutable std::vector<ContactReport> contacts;  // Contacts()'s list, its room made once

  btMultiBodyPoint2Point* grasp = nullptr;
  int grasped = -1;

  btCollisionShape* Keep(std::unique_ptr<btCollisionShape> shape);  // owned here
  btCollisionShape* MakeShape(const geometry::CollisionShape& part);

  // One compound of `parts` (poses X_LS in a frame L) in the collider's frame C, given X_CL.
  btCollisionShape* MakeCompound(const std::vector<geometry::CollisionShape>& parts,
                                 const Eigen::Isometry3d& X_CL);

  btMultiBodyLinkCollider* AddCollider(btMultiBody* body, int link, btCollisionShape* shape,
                                       int group, int mask, double friction, std::string name);
  void SyncTransforms(btMultiBody* body);  // colliders to the body's joint positions

  // The wrench that holds the sensor's payload (Newton's second law for the payload): it carries
  // the grasp force f_WH on to the handle, resists the contacts on the hand, and accelerates and
  // holds up the payload's mass. Contacts count on the whole last link (the hand is most of it).
  void UpdateWrench();

  // Adds the chain's joints and links after Bullet link arm_link0 (set by the caller, with the
  // chain's base already set up), its colliders and joint limits, and adds the body to the world.
  void BuildArm(const geometry::KinematicChain& chain, const VectorJ& q0,
                std::unique_ptr<btMultiBody> body);
  // No hidden damping or speed clamp, gyroscopic terms on, awake.
  void Configure(btMultiBody* body);
  // The solver's room for the bodies and constraints in the world now and kPool full manifolds
  // of contacts (preallocated_bullet.h): after adding a body or a constraint.
  void Reserve();
};

}  // namespace ajar::physics
