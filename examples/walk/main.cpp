// soccerbiped-walk: the SIMBICON walk with speed, heading, turns and pushes.
// Exit status: 0 no fall, 1 fell, 2 bad input, 3 internal error (please report).

// The program is soccerbiped::programs::walk() (examples/walk/walk_program.cpp)
// over the installation's backends.

#include "soccerbiped/programs/programs.hpp"

int main(int argc, char** argv) {
  soccerbiped::BackendRegistry backends;
  soccerbiped::programs::register_builtin_backends(backends);
  return soccerbiped::programs::walk(backends, argc, argv);
}
