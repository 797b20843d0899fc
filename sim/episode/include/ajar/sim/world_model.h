#pragma once
// The robot's collision model of a world file's static scene, for the robot's own checks and
// planning (FCL, through geometry::CollisionWorld). It is built from the world description, the
// same that builds the Bullet scene, but it is the robot's belief: it knows nothing of where a
// mechanism has moved to since.
#include "ajar/config/world_spec.h"
#include "ajar/geometry/collision_world.h"

namespace ajar::sim {

/// A CollisionWorld with one object per furniture piece, named "furniture/<name>" (a URDF
/// mechanism's base-link shapes are furniture already: "furniture/<mechanism>/<base link>"; a piece
/// marked FurnitureSpec::unmodelled is left out: the robot does not know it is there), and
/// one per mechanism, named "mechanism/<name>", holding its moving body's shapes and its handle's
/// shape at the closed pose (X_WM X_MS). The robot itself is not in it.
geometry::CollisionWorld BuildCollisionWorld(const config::WorldSpec& world);

}  // namespace ajar::sim
