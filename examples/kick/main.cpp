// soccerbiped-kick: Walk to the ball and kick it into the goal from a distance, or a commanded distance toward a target on an open field.
// Exit status: 0 goal scored (kick: or the open-field kick done) without a fall,
// 1 the task failed, 2 bad input, 3 internal error (please report).

// The program is soccerbiped::programs::kick() (examples/kick/kick_program.cpp)
// over the installation's backends.

#include "soccerbiped/programs/programs.hpp"

int main(int argc, char** argv) {
  soccerbiped::BackendRegistry backends;
  soccerbiped::programs::register_builtin_backends(backends);
  return soccerbiped::programs::kick(backends, argc, argv);
}
