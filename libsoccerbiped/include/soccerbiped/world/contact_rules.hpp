#pragma once
/// @file
/// Which contact material applies to which pair of objects — the same rule on
/// every backend, so it lives here rather than in each of them.

#include "soccerbiped/model/contact_forces.hpp"
#include "soccerbiped/world/world_config.hpp"

namespace soccerbiped {

/// The kinds of object a world holds, as far as contact goes.
enum class ObjectKind { kGround, kCharacter, kBall, kBox };

/// The material of a contact between kinds `a` and `b` (either order):
/// character–ground, ball–ground, ball–character, ball–ball or ball–box
/// (ball_other), character–character or character–box (character_other).
/// Null for pairs that never touch: the ground and static boxes among themselves.
/// (A character's bodies never touch each other; that is the backend's to keep.)
const ContactMaterial* contact_material(const WorldConfig& config, ObjectKind a, ObjectKind b);

/// How a contact with an object of `kind` is reported in ContactForces.
ContactPartner contact_partner(ObjectKind kind);

}  // namespace soccerbiped
