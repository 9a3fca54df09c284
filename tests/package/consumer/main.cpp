// Uses the installed SoccerBiped: loads the installed character file, builds a
// world on every linked backend, checks that a ball falls and the character
// stands on the ground, and walks it for 2 s with the loop the README shows.
// Exit 0 on success.

#include <cmath>
#include <cstdio>

#include <vector>

#include <soccerbiped/control/walk_controller.hpp>
#include <soccerbiped/control/walk_controller_loader.hpp>
#include <soccerbiped/model/character_loader.hpp>
#include <soccerbiped/world/backend_registry.hpp>
#ifdef CONSUMER_HAS_ODE
#include <soccerbiped/ode/ode_backend.hpp>
#endif
#ifdef CONSUMER_HAS_BULLET
#include <soccerbiped/bullet/bullet_backend.hpp>
#endif
#ifdef CONSUMER_HAS_MUJOCO
#include <soccerbiped/mujoco/mujoco_backend.hpp>
#endif

// The README's loop: 2 s of walking; true if the pelvis stays up and the COM moves on.
bool walks(soccerbiped::World& world, const soccerbiped::CharacterModel& biped) {
  using namespace soccerbiped;
  CharacterPose pose = biped.default_pose;
  pose.v_W = Eigen::Vector3d(0.4, 0.25, 0.0);  // as a step in progress
  const CharacterId id = world.add_character(biped, pose);
  const double dt = 1.0 / 2000.0;
  const WalkController walk(biped, default_walk_controller(biped), dt);
  WalkMemory memory = walk.initial_memory();
  WalkCommand command;
  CharacterState state;
  std::vector<Eigen::Vector3d> tau(biped.joints.size());
  for (int i = 0; i < 4000; ++i) {
    world.read_character_state(id, &state);
    walk.compute(state, command, memory, tau.data());
    world.add_joint_torques(id, tau.data(), static_cast<int>(tau.size()));
    world.step(dt);
  }
  world.read_character_state(id, &state);
  return state.bodies[biped.root].p_WB.z() > 0.55 && state.p_WCom.x() > 1.0 && walk.status(memory).steps_taken > 3;
}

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
#ifdef CONSUMER_HAS_MUJOCO
  mujoco::register_backend(registry);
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
    auto walking_world = registry.create(name);
    const bool walked = walks(*walking_world, model);
    std::printf("%s: walks 2 s: %s\n", name.c_str(), walked ? "ok" : "FAILED");
    failures += walked ? 0 : 1;
  }
  if (registry.names().empty()) std::printf("no backend linked\n");
  return failures == 0 && !registry.names().empty() ? 0 : 1;
}
