#include "soccerbiped/soccer/strike_aim.hpp"

#include <algorithm>
#include <cmath>

#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {

StrikePoint choose_strike_point(const Eigen::Vector2d& p_WBall, double ball_radius, double foot_direction,
                                const Eigen::Vector2d& target_W, double offset_per_rad, double max_offset) {
  const Eigen::Vector2d to = target_W - p_WBall;
  const double wanted = std::atan2(to.y(), to.x());
  const double deflection = wrap_angle(wanted - foot_direction);  // + : the ball must go left
  StrikePoint s;
  s.offset = std::clamp(-offset_per_rad * deflection, -max_offset, max_offset);
  const Eigen::Vector2d forward(std::cos(foot_direction), std::sin(foot_direction));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const double lateral = std::clamp(s.offset, -ball_radius, ball_radius);
  s.p_W = p_WBall + lateral * left - std::sqrt(ball_radius * ball_radius - lateral * lateral) * forward;
  return s;
}

}  // namespace soccerbiped
