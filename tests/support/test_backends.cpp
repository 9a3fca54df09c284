#include "test_backends.hpp"

#ifdef SOCCERBIPED_HAVE_ODE
#include "soccerbiped/ode/ode_backend.hpp"
#endif
#ifdef SOCCERBIPED_HAVE_BULLET
#include "soccerbiped/bullet/bullet_backend.hpp"
#endif

namespace soccerbiped::testing {

const BackendRegistry& backends() {
  static const BackendRegistry registry = [] {
    BackendRegistry r;
#ifdef SOCCERBIPED_HAVE_ODE
    ode::register_backend(r);
#endif
#ifdef SOCCERBIPED_HAVE_BULLET
    bullet::register_backend(r);
#endif
    return r;
  }();
  return registry;
}

std::vector<std::string> backend_names() { return backends().names(); }

}  // namespace soccerbiped::testing
