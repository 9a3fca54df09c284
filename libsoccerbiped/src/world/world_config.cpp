#include "soccerbiped/world/world_config.hpp"

#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {
namespace {

void check_material(const ContactMaterial& m, const char* name) {
  auto bad = [&](const char* field, const char* rule, double value) {
    throw DataError("world config", fmt::format("{}.{}", name, field),
                    fmt::format("must be {}, got {}", rule, value));
  };
  if (!std::isfinite(m.friction) || m.friction < 0.0) bad("friction", ">= 0", m.friction);
  if (!std::isfinite(m.restitution) || m.restitution < 0.0 || m.restitution > 1.0)
    bad("restitution", "in [0, 1]", m.restitution);
  if (!std::isfinite(m.bounce_velocity) || m.bounce_velocity < 0.0)
    bad("bounce_velocity", ">= 0", m.bounce_velocity);
  if (!std::isfinite(m.stiffness) || m.stiffness <= 0.0) bad("stiffness", "> 0 [N/m]", m.stiffness);
  if (!std::isfinite(m.damping) || m.damping < 0.0) bad("damping", ">= 0 [N·s/m]", m.damping);
}

}  // namespace

SoftConstraint soft_constraint(const ContactMaterial& material, double dt) {
  const double spring = dt * material.stiffness;
  return {spring / (spring + material.damping), 1.0 / (spring + material.damping)};
}

void WorldConfig::validate() const {
  if (!gravity_W.allFinite())
    throw DataError("world config", "gravity", "must be finite");
  check_material(character_ground, "character_ground");
  check_material(character_other, "character_other");
  check_material(ball_ground, "ball_ground");
  check_material(ball_character, "ball_character");
  check_material(ball_other, "ball_other");
  if (solver_iterations < 1)
    throw DataError("world config", "solver_iterations",
                    fmt::format("must be >= 1, got {}", solver_iterations));
}

}  // namespace soccerbiped
