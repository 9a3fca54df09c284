#pragma once
// "my-ode": a user's backend, forwarding every World call to an ODE world
// (what an adapter over another engine would be, minus the engine). With
// `reverse_torques` it breaks one rule on purpose: joint torques act backwards.

#include <memory>
#include <vector>

#include <soccerbiped/ode/ode_backend.hpp>
#include <soccerbiped/world/backend_registry.hpp>

namespace my {

using namespace soccerbiped;

class ForwardingWorld final : public World {
 public:
  ForwardingWorld(std::unique_ptr<World> inner, bool reverse_torques)
      : inner_(std::move(inner)), reverse_(reverse_torques) {}

  std::string backend_name() const override { return "my-ode"; }
  const WorldConfig& config() const override { return inner_->config(); }
  CharacterId add_character(const CharacterModel& m, const CharacterPose& p) override { return inner_->add_character(m, p); }
  BallId add_ball(const BallParams& p, const BallState& s) override { return inner_->add_ball(p, s); }
  BoxId add_static_box(const StaticBox& b) override { return inner_->add_static_box(b); }
  void add_joint_torques(CharacterId id, const Eigen::Vector3d* tau_W, int count) override {
    if (!reverse_) return inner_->add_joint_torques(id, tau_W, count);
    std::vector<Eigen::Vector3d> reversed(tau_W, tau_W + count);
    for (Eigen::Vector3d& t : reversed) t = -t;
    inner_->add_joint_torques(id, reversed.data(), count);
  }
  void add_body_force(CharacterId id, int body, const Eigen::Vector3d& f) override { inner_->add_body_force(id, body, f); }
  void add_body_force_at(CharacterId id, int body, const Eigen::Vector3d& f, const Eigen::Vector3d& p) override {
    inner_->add_body_force_at(id, body, f, p);
  }
  void set_ground_contact(CharacterId id, int body, bool on) override { inner_->set_ground_contact(id, body, on); }
  void set_ball_state(BallId id, const BallState& s) override { inner_->set_ball_state(id, s); }
  void step(double dt) override { inner_->step(dt); }
  void read_character_state(CharacterId id, CharacterState* out) const override { inner_->read_character_state(id, out); }
  BallState ball_state(BallId id) const override { return inner_->ball_state(id); }
  const CharacterModel& character_model(CharacterId id) const override { return inner_->character_model(id); }
  double time() const override { return inner_->time(); }
  std::int64_t steps() const override { return inner_->steps(); }

 private:
  std::unique_ptr<World> inner_;
  bool reverse_;
};


/// Registers "my-ode".
inline void register_my_ode(BackendRegistry& registry, bool reverse_torques = false) {
  registry.add("my-ode", [reverse_torques](const WorldConfig& config) -> std::unique_ptr<World> {
    return std::make_unique<ForwardingWorld>(soccerbiped::ode::make_world(config), reverse_torques);
  });
}

}  // namespace my
