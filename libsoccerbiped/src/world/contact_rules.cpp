#include "soccerbiped/world/contact_rules.hpp"

namespace soccerbiped {

const ContactMaterial* contact_material(const WorldConfig& config, ObjectKind a, ObjectKind b) {
  auto is = [&](ObjectKind x, ObjectKind y) { return (a == x && b == y) || (a == y && b == x); };
  using K = ObjectKind;
  if (is(K::kCharacter, K::kGround)) return &config.character_ground;
  if (is(K::kCharacter, K::kCharacter) || is(K::kCharacter, K::kBox)) return &config.character_other;
  if (is(K::kBall, K::kGround)) return &config.ball_ground;
  if (is(K::kBall, K::kCharacter)) return &config.ball_character;
  if (is(K::kBall, K::kBall) || is(K::kBall, K::kBox)) return &config.ball_other;
  return nullptr;
}

ContactPartner contact_partner(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kGround: return ContactPartner::kGround;
    case ObjectKind::kBall: return ContactPartner::kBall;
    case ObjectKind::kCharacter:
    case ObjectKind::kBox: break;
  }
  return ContactPartner::kOther;
}

}  // namespace soccerbiped
