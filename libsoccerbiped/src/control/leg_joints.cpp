#include "soccerbiped/control/leg_joints.hpp"

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

LegJoints find_leg_joints(const CharacterModel& model, const std::string& source) {
  LegJoints legs;
  for (int side = 0; side < 2; ++side) {
    const char* p = side == 0 ? "l" : "r";
    legs.hip[side] = model.joint_index(std::string(p) + "Hip");
    legs.knee[side] = model.joint_index(std::string(p) + "Knee");
    legs.ankle[side] = model.joint_index(std::string(p) + "Ankle");
    if (legs.hip[side] < 0 || legs.knee[side] < 0 || legs.ankle[side] < 0)
      throw DataError(source, "/", fmt::format("character '{}' needs joints {}Hip, {}Knee and {}Ankle", model.name,
                                               p, p, p));
    legs.geometry[side] = leg_geometry(model, legs.hip[side], legs.knee[side], legs.ankle[side]);
    if (model.joints[legs.hip[side]].parent != model.root)
      throw DataError(source, "/", fmt::format("{}Hip must connect a leg to the root body", p));
  }
  const std::size_t nj = model.joints.size();
  for (int side = 0; side < 2; ++side) {
    legs.in_leg[side].assign(nj, false);
    std::vector<bool> body_in_leg(model.bodies.size(), false);
    body_in_leg[model.joints[legs.hip[side]].child] = true;
    for (std::size_t j = 0; j < nj; ++j) {
      if (static_cast<int>(j) == legs.hip[side] || body_in_leg[model.joints[j].parent]) {
        legs.in_leg[side][j] = true;
        body_in_leg[model.joints[j].child] = true;
      }
    }
  }
  return legs;
}

}  // namespace soccerbiped
