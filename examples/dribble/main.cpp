// soccerbiped-dribble: Walk to the ball (even a rolling one) and dribble it into the goal.
// Exit status: 0 goal scored (kick: or the open-field kick done) without a fall,
// 1 the task failed, 2 bad input, 3 internal error (please report).

// The program is soccerbiped::programs::dribble() (examples/dribble/dribble_program.cpp)
// over the installation's backends.

#include "soccerbiped/programs/programs.hpp"

int main(int argc, char** argv) {
  soccerbiped::BackendRegistry backends;
  soccerbiped::programs::register_builtin_backends(backends);
  return soccerbiped::programs::dribble(backends, argc, argv);
}
