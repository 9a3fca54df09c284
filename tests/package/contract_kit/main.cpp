// A user-defined backend run through the installed contract kit.
//
//   my_backend_contract good [catch2 options]      -> the kit on "ode" and "my-ode"
//   my_backend_contract reversed [catch2 options]  -> "my-ode" turns joint torques backwards
//
// "reversed" breaks one rule on purpose so the test can show that the kit
// catches a bad backend.

#include <cstring>
#include <vector>

#include <soccerbiped/contract/contract.hpp>

#include "my_backend.hpp"

int main(int argc, char** argv) {
  const bool reversed = argc > 1 && std::strcmp(argv[1], "reversed") == 0;
  soccerbiped::BackendRegistry registry;
  soccerbiped::ode::register_backend(registry);
  my::register_my_ode(registry, reversed);
  // argv[1] is ours; Catch2 gets the program name and the rest.
  std::vector<char*> args{argv[0]};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  return soccerbiped::contract::run(registry, static_cast<int>(args.size()), args.data());
}
