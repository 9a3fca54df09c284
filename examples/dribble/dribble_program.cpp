// soccerbiped-dribble: Walk to the ball (even a rolling one) and dribble it into the goal.
// Exit status: 0 goal scored (kick: or the open-field kick done) without a fall,
// 1 the task failed, 2 bad input, 3 internal error (please report).

#include "example_cli.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/programs/programs.hpp"

namespace soccerbiped::programs {

int dribble(const BackendRegistry& backends, int argc, char** argv) {
  CLI::App app("Walk to the ball (even a rolling one) and dribble it into the goal.", "soccerbiped-dribble");
  examples::CommonOptions common;
  common.duration = 60.0;
  examples::add_common_options(app, common, backends);
  examples::SoccerOptions soccer;
  examples::add_soccer_options(app, soccer, /*kick=*/false);
  examples::LearningOptions learning;
  examples::add_learning_options(app, learning);

  return examples::guarded_main(app, argc, argv, [&] {
    Scenario s;
    s.skill = ScenarioSkill::kDribble;
    examples::apply_common_options(common, backends, &s);
    examples::apply_soccer_options(common, soccer, ScenarioSkill::kDribble, &s);
    examples::apply_learning_options(learning, &s);
    return examples::finish(common, run_scenario(s, backends));
  });
}

}  // namespace soccerbiped::programs
