// soccerbiped-eval: seeded batch evaluation (see eval_program.cpp and
// examples/eval/README.md). The program is soccerbiped::programs::eval() over
// the installation's backends.

#include "soccerbiped/programs/programs.hpp"

int main(int argc, char** argv) {
  soccerbiped::BackendRegistry backends;
  soccerbiped::programs::register_builtin_backends(backends);
  return soccerbiped::programs::eval(backends, argc, argv);
}
