// Uses the installed SoccerBiped: loads the installed character file, builds a
// world on every linked backend, and checks that a ball falls and the
// character stands on the ground. Exit 0 on success.

#include <cmath>
#include <cstdio>

#include <soccerbiped/world/backend_registry.hpp>
#include <soccerbiped/model/character_loader.hpp>
#ifdef CONSUMER_HAS_ODE
#include <soccerbiped/ode/ode_backend.hpp>
#endif
#ifdef CONSUMER_HAS_BULLET
#include <soccerbiped/bullet/bullet_backend.hpp>
#endif

int main() {
  using namespace soccerbiped;
  const CharacterModel model = load_character_file(CONSUMER_DATA_DIR "/characters/biped90.json");
  if (std::abs(model.total_mass() - 90.0) > 1e-9) {
    std::printf("installed character weighs %.9f kg, not 90\n", model.total_mass());
    return 1;
  }

  BackendRegistry registry;
#ifdef CONSUMER_HAS_ODE
  ode::register_backend(registry);
#endif
#ifdef CONSUMER_HAS_BULLET
  bullet::register_backend(registry);
#endif
  int failures = 0;
  for (const std::string& name : registry.names()) {
    auto world = registry.create(name);
    const CharacterId biped = world->add_character(model, model.default_pose);
    BallState ball0;
    ball0.p_WBl = Eigen::Vector3d(2.0, 0.0, 1.0);
    const BallId ball = world->add_ball(BallParams{}, ball0);
    for (int i = 0; i < 400; ++i) world->step(1.0 / 2000.0);  // 0.2 s
    CharacterState s;
    world->read_character_state(biped, &s);
    const double ball_z = world->ball_state(ball).p_WBl.z();
    const bool ok = ball_z < 0.85 && ball_z > 0.75 && s.foot_grf_W[0].z() + s.foot_grf_W[1].z() > 100.0;
    std::printf("%s: ball z %.3f m, foot load %.0f N: %s\n", name.c_str(), ball_z,
                s.foot_grf_W[0].z() + s.foot_grf_W[1].z(), ok ? "ok" : "FAILED");
    failures += ok ? 0 : 1;
  }
  if (registry.names().empty()) std::printf("no backend linked\n");
  return failures == 0 && !registry.names().empty() ? 0 : 1;
}
