#include "ajar/sim/world_model.h"

namespace ajar::sim {

using config::FurnitureSpec;
using config::MechanismSpec;
using config::WorldSpec;

geometry::CollisionWorld BuildCollisionWorld(const WorldSpec& world) {
  geometry::CollisionWorld model;
  for (const FurnitureSpec& piece : world.furniture) {
    if (piece.unmodelled) continue;  // in the simulator only
    model.AddShape("furniture/" + piece.name, piece.shape, piece.X_WF * piece.shape.X_LS);
  }
  for (const MechanismSpec& mechanism : world.mechanisms) {
    const std::string name = "mechanism/" + mechanism.name;
    for (const geometry::CollisionShape& shape : mechanism.shapes)
      model.AddShape(name, shape, mechanism.X_WM * shape.X_LS);
    if (mechanism.handle_shape)
      model.AddShape(name, *mechanism.handle_shape, mechanism.X_WM * mechanism.handle_shape->X_LS);
  }
  return model;
}

}  // namespace ajar::sim
