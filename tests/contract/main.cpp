// The backend contract suite (the installed kit, contract/) on every backend
// this build has.
#include "soccerbiped/contract/contract.hpp"
#include "soccerbiped_builtin_backends.hpp"

int main(int argc, char** argv) { return soccerbiped::contract::run(soccerbiped::builtin_backends(), argc, argv); }
