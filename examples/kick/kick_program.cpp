// soccerbiped-kick: Walk to the ball and kick it into the goal from a distance, or a commanded distance toward a target on an open field.
// Exit status: 0 goal scored (kick: or the open-field kick done) without a fall,
// 1 the task failed, 2 bad input, 3 internal error (please report).

#include "example_cli.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/programs/programs.hpp"

namespace soccerbiped::programs {

int kick(const BackendRegistry& backends, int argc, char** argv) {
  CLI::App app("Walk to the ball and kick it into the goal from a distance, or a commanded distance toward a target on an open field.", "soccerbiped-kick");
  examples::CommonOptions common;
  common.duration = 30.0;
  examples::add_common_options(app, common, backends);
  examples::SoccerOptions soccer;
  examples::add_soccer_options(app, soccer, /*kick=*/true);
  examples::LearningOptions learning;
  examples::add_learning_options(app, learning);

  return examples::guarded_main(app, argc, argv, [&] {
    Scenario s;
    s.skill = ScenarioSkill::kKick;
    examples::apply_common_options(common, backends, &s);
    examples::apply_soccer_options(common, soccer, ScenarioSkill::kKick, &s);
    examples::apply_learning_options(learning, &s);
    return examples::finish(common, run_scenario(s, backends));
  });
}

}  // namespace soccerbiped::programs
