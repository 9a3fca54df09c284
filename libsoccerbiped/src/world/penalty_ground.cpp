#include "soccerbiped/world/penalty_ground.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

const char* contact_model_name(ContactModel model) {
  return model == ContactModel::kPenalty ? "penalty" : "engine";
}

ContactModel parse_contact_model(const std::string& text, const std::string& source) {
  if (text == "engine") return ContactModel::kEngine;
  if (text == "penalty") return ContactModel::kPenalty;
  throw DataError(source, text, "unknown contact model (expected engine or penalty)");
}

PenaltyGround::PenaltyGround(World* world, CharacterId id, const CharacterModel& model)
    : world_(world), id_(id), params_(model.penalty_contact) {
  params_.validate("penalty_contact");
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const BodyDef& body = model.bodies[b];
    if (body.contact_points_B.empty()) continue;
    bodies_.push_back(static_cast<int>(b));
    for (const Eigen::Vector3d& p_B : body.contact_points_B) {
      PenaltyPoint point;
      point.body = static_cast<int>(b);
      point.p_B = p_B;
      points_.push_back(point);
    }
  }
  if (points_.empty())
    throw DataError("--contact", "penalty",
                    fmt::format("character '{}' has no contact points (\"contact_points\" of its foot bodies)",
                                model.name));
  for (int b : bodies_) world_->set_ground_contact(id_, b, false);
}

void PenaltyGround::apply(const CharacterState& state) {
  for (PenaltyPoint& point : points_) {
    const BodyState& body = state.bodies[point.body];
    const Eigen::Vector3d r_W = body.q_WB * point.p_B;  // COM to point [m], W
    point.p_W = body.p_WB + r_W;
    const Eigen::Vector3d v_W = body.v_WB + body.w_WB.cross(r_W);
    point.f_W = penalty_contact_force(params_, point.p_W, v_W, &point.memory);
    if (!point.f_W.isZero()) world_->add_body_force_at(id_, point.body, point.f_W, point.p_W);
  }
}

void PenaltyGround::report_into(CharacterState* state) const {
  for (const PenaltyPoint& point : points_)
    state->bodies[point.body].contact.add(ContactPartner::kGround, point.f_W, point.memory.touching);
  sum_foot_forces(world_->character_model(id_), state);
}

std::vector<std::string> penalty_stability_warnings(const CharacterModel& model, double dt) {
  // A foot's points share its bodies' mass; a body outside the feet carries its own.
  std::map<std::string, std::pair<double, int>> carriers;  // name → (mass [kg], points)
  for (const BodyDef& body : model.bodies) {
    const std::string name = body.foot == FootSide::kLeft    ? "left foot"
                             : body.foot == FootSide::kRight ? "right foot"
                                                             : "body '" + body.name + "'";
    if (body.foot == FootSide::kNone && body.contact_points_B.empty()) continue;
    auto& [mass, points] = carriers[name];
    mass += body.mass;
    points += static_cast<int>(body.contact_points_B.size());
  }
  std::vector<std::string> warnings;
  for (const auto& [name, carrier] : carriers) {
    const auto [mass, points] = carrier;
    if (points == 0) continue;
    const double per_point = mass / points;
    if (!penalty_contact_stable(model.penalty_contact, per_point, dt))
      warnings.push_back(fmt::format(
          "penalty_contact: k_normal {} / d_normal {} / k_tangent {} / d_tangent {} are not stable at dt {} s on the "
          "{} ({:.3g} kg per point; needs sqrt(k/m)·dt < 2 and d·dt/m < 2 for each spring)",
          model.penalty_contact.k_normal, model.penalty_contact.d_normal, model.penalty_contact.k_tangent,
          model.penalty_contact.d_tangent, dt, name, per_point));
  }
  return warnings;
}

}  // namespace soccerbiped
