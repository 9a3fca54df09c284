// A user's own main: the installed soccerbiped-walk program, with the
// installation's backends and one more ("my-ode"), so `--backend my-ode` and
// every other option work as in soccerbiped-walk.

#include <soccerbiped/programs/programs.hpp>

#include "my_backend.hpp"

int main(int argc, char** argv) {
  soccerbiped::BackendRegistry backends;
  soccerbiped::programs::register_builtin_backends(backends);
  my::register_my_ode(backends);
  return soccerbiped::programs::walk(backends, argc, argv);
}
