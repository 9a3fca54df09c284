#include "ball_drop.hpp"

#include <algorithm>

namespace soccerbiped::testing {

double first_bounce_height(World& world, double drop_height, double x, double y) {
  constexpr double kDt = 1.0 / 2000.0;
  const BallParams params;
  BallState s0;
  s0.p_WBl = Eigen::Vector3d(x, y, drop_height + params.radius);
  const BallId ball = world.add_ball(params, s0);
  bool bounced = false;
  double apex = 0.0;
  for (int i = 0; i < 20000; ++i) {
    world.step(kDt);
    const BallState s = world.ball_state(ball);
    if (!bounced && s.v_WBl.z() > 0.0) bounced = true;
    if (bounced) {
      apex = std::max(apex, s.p_WBl.z());
      if (s.v_WBl.z() < 0.0) break;
    }
  }
  return apex - params.radius;
}

}  // namespace soccerbiped::testing
