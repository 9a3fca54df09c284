// A user-defined backend run through the installed contract kit.
//
//   my_backend_contract good [catch2 options]      -> the kit on "ode" and "my-ode"
//   my_backend_contract reversed [catch2 options]  -> "my-ode" turns joint torques backwards
//
// "my-ode" forwards every World call to an ODE world; "reversed" breaks one
// rule on purpose so the test can show that the kit catches a bad backend.

#include <cstring>
#include <memory>
#include <vector>

#include <soccerbiped/contract/contract.hpp>
#include <soccerbiped/ode/ode_backend.hpp>
#include <soccerbiped/world/backend_registry.hpp>

namespace {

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

}  // namespace

int main(int argc, char** argv) {
  const bool reversed = argc > 1 && std::strcmp(argv[1], "reversed") == 0;
  BackendRegistry registry;
  soccerbiped::ode::register_backend(registry);
  registry.add("my-ode", [reversed](const WorldConfig& config) -> std::unique_ptr<World> {
    return std::make_unique<ForwardingWorld>(soccerbiped::ode::make_world(config), reversed);
  });
  // argv[1] is ours; Catch2 gets the program name and the rest.
  std::vector<char*> args{argv[0]};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  return soccerbiped::contract::run(registry, static_cast<int>(args.size()), args.data());
}
