#pragma once
/// @file
/// The legs of a character as the walk sees them: hip, knee and ankle joints
/// by side, their two-link geometry, and which joints belong to each leg.

#include <array>
#include <string>
#include <vector>

#include "soccerbiped/control/side.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/leg_ik.hpp"

namespace soccerbiped {

struct LegJoints {
  std::array<int, 2> hip{-1, -1}, knee{-1, -1}, ankle{-1, -1};  ///< joint indices, by side (0 left, 1 right)
  std::array<LegGeometry, 2> geometry;                          ///< by side
  /// Per side, per joint: the hip and every joint below it.
  std::array<std::vector<bool>, 2> in_leg;

  int hip_of(Side s) const { return hip[index_of(s)]; }
  int knee_of(Side s) const { return knee[index_of(s)]; }
  int ankle_of(Side s) const { return ankle[index_of(s)]; }
  /// Hip to ankle with the leg straight [m].
  double length(Side s) const { return geometry[index_of(s)].thigh + geometry[index_of(s)].shank_S.norm(); }
};

/// Finds lHip/lKnee/lAnkle and rHip/rKnee/rAnkle. Throws DataError (source
/// `source`) if a joint is missing or a hip does not hang off the root.
LegJoints find_leg_joints(const CharacterModel& model, const std::string& source);

}  // namespace soccerbiped
