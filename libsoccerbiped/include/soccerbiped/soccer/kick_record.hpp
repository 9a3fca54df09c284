#pragma once
/// @file
/// One kick (or dribble tap), as planned and as it happened: the skill fills
/// what it planned and saw at contact, the runner what the ball did after.

#include <optional>

#include <Eigen/Core>

#include "soccerbiped/control/side.hpp"
#include "soccerbiped/soccer/strike_aim.hpp"

namespace soccerbiped {

struct KickRecord {
  // Planned, as the kick step began.
  double start_time = 0.0;           ///< the kick step began [s]
  double strength = 0.0;             ///< the swing's strength, in [0, 1.5] (a footstep-dribble touch: its commanded toe speed [m/s])
  double com_speed = 0.0;            ///< COM speed along the strike line as the step began [m/s]
  Side leg = Side::kRight;
  StrikePoint strike;                ///< the planned strike point
  // Seen at the first foot–ball contact.
  std::optional<double> contact_time;  ///< [s]
  double foot_speed = 0.0;           ///< kicking toe speed [m/s]
  std::optional<Eigen::Vector3d> contact_p_W;  ///< the ball centre then [m], W
  double contact_offset = 0.0;       ///< toe centre's lateral offset from the ball centre, + left [m]
  double toe_yaw = 0.0;              ///< the toe's heading [rad], W
  double toe_motion_direction = 0.0; ///< heading of the toe's horizontal velocity [rad], W
  // Measured after contact (by the runner).
  double ball_speed = 0.0;           ///< largest ball speed within 0.1 s after contact [m/s]
  double launch_direction = 0.0;     ///< heading of the ball's velocity at that speed [rad], W
  std::optional<double> rest_distance;       ///< contact point to where the ball came to rest [m]
  std::optional<double> commanded_distance;  ///< [m]
  bool walking_after = false;        ///< no fall, and steps, in the linger time after the kick
  int attempt = 1;                   ///< which kick this is (a ball left short is kicked again)
};

}  // namespace soccerbiped
