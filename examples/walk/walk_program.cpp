// soccerbiped-walk: the SIMBICON walk with speed, heading, turns and pushes.
// Exit status: 0 no fall, 1 fell, 2 bad input, 3 internal error (please report).

#include "example_cli.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "soccerbiped/programs/programs.hpp"

namespace soccerbiped::programs {

int walk(const BackendRegistry& backends, int argc, char** argv) {
  CLI::App app("Walk the biped: SIMBICON gait with balance feedback, speed and heading control.",
               "soccerbiped-walk");
  examples::CommonOptions common;
  examples::add_common_options(app, common, backends);
  examples::WalkOptions walk;
  examples::add_walk_options(app, walk);
  examples::LearningOptions learning;
  examples::add_learning_options(app, learning);

  return examples::guarded_main(app, argc, argv, [&] {
    Scenario s;
    examples::apply_common_options(common, backends, &s);
    examples::apply_walk_options(app, walk, &s);
    examples::apply_learning_options(learning, &s);
    return examples::finish(common, run_scenario(s, backends));
  });
}

}  // namespace soccerbiped::programs
