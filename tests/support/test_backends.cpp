#include "test_backends.hpp"

#include "soccerbiped_builtin_backends.hpp"

namespace soccerbiped::testing {

const BackendRegistry& backends() { return builtin_backends(); }

std::vector<std::string> backend_names() { return backends().names(); }

bool soccer_tuned(const std::string& backend) { return backend == "ode" || backend == "bullet"; }

}  // namespace soccerbiped::testing
