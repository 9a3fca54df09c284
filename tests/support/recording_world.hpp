#pragma once
// An engine-free World for tests of what the core hands to a world.

#include <string>
#include <utility>
#include <vector>

#include "soccerbiped/world/world.hpp"

namespace soccerbiped::testing {

/// A World without an engine: it remembers the ground-contact switches and
/// the forces it is given (or, with `can_switch` off, refuses to switch as a
/// backend without set_ground_contact does), and steps nothing.
class RecordingWorld final : public World {
 public:
  struct Force { int body; Eigen::Vector3d f_W, p_W; };
  std::vector<std::pair<int, bool>> ground_switches;
  std::vector<Force> forces;
  CharacterModel model;
  WorldConfig world_config;

  std::string backend_name() const override { return "recording"; }
  const WorldConfig& config() const override { return world_config; }
  CharacterId add_character(const CharacterModel& m, const CharacterPose&) override {
    model = m;
    return CharacterId{0};
  }
  BallId add_ball(const BallParams&, const BallState&) override { return BallId{0}; }
  BoxId add_static_box(const StaticBox&) override { return BoxId{0}; }
  void add_joint_torques(CharacterId, const Eigen::Vector3d*, int) override {}
  void add_body_force(CharacterId, int, const Eigen::Vector3d&) override {}
  void add_body_force_at(CharacterId, int body, const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_W) override {
    forces.push_back({body, f_W, p_W});
  }
  bool can_switch = true;
  void set_ground_contact(CharacterId id, int body, bool enabled) override {
    if (!can_switch) World::set_ground_contact(id, body, enabled);
    ground_switches.emplace_back(body, enabled);
  }
  void set_ball_state(BallId, const BallState&) override {}
  void step(double) override {}
  void read_character_state(CharacterId, CharacterState*) const override {}
  BallState ball_state(BallId) const override { return {}; }
  const CharacterModel& character_model(CharacterId) const override { return model; }
  double time() const override { return 0.0; }
  std::int64_t steps() const override { return 0; }
};

}  // namespace soccerbiped::testing
