#pragma once
/// @file
/// The dribble planned in footsteps (FootstepDribbleDef): at a touch-down,
/// the step about to swing is planned from the ball.
///
///   d̂ = unit(aim − ball), turned at most max_direction from the stance foot
///   touch:   toe passes ball − contact_offset·d̂ at v_toe·d̂, lands at
///            ball − (landing_offset − landing_follow·v_toe)·d̂
///   v_toe:   the toe speed whose launch law sends the ball `travel` [m],
///            or softer where only a softer touch lands within the step's bounds
///   line-up: behind the ball on its line, the steps to the touch share the
///            way evenly, the ball foot in the ball's lane; the walker heads
///            for that lane (with shorter steps while it still turns), keeps
///            lining up near the edge of the line's cone
///            (hysteresis), and from standing steps back to make room for a
///            ball at its toes
///   approach: straight to a point behind the ball (beside it first when
///            the straight way passes the ball too near, or by how far
///            behind it the walker is), stopping to turn on the spot (or,
///            opt-in, near the point: facing the aim, side and backward
///            steps round to it); the directions from between the feet,
///            spot turns only from standing
///
/// A kick (DribbleSituation::kick_travel, FootstepKickDef) is planned the
/// same way, its touch a strike: along the aim only, at the toe speed of the
/// kick's measured law for the distance, from a wind-up, the foot landing
/// turned to the aim and up to FootstepKickDef::max_length ahead.
///
/// Every step stays within what the footstep walk is measured to land: its
/// length and width near the last step's, its turn bounded. Everything is in
/// the world frame W; a step is framed by the stance foot's yaw turned half
/// the step's turn, where the bounds hold.

#include <optional>

#include <Eigen/Core>

#include "soccerbiped/control/side.hpp"
#include "soccerbiped/control/walk_command.hpp"
#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/soccer/soccer_controller_def.hpp"

namespace soccerbiped {

/// What the walker knows at a touch-down.
struct DribbleSituation {
  Eigen::Vector2d p_WStance = Eigen::Vector2d::Zero();  ///< the new stance ankle [m], W
  Eigen::Vector2d p_WSwing = Eigen::Vector2d::Zero();   ///< the swing ankle, where the last step began [m], W
  Side swing = Side::kRight;                            ///< the foot about to swing
  double stance_yaw = 0.0;                              ///< the stance foot's heading [rad]
  double step_time = 0.5;                               ///< the coming step's expected duration [s]
  Eigen::Vector2d p_WBall = Eigen::Vector2d::Zero();    ///< [m], W
  Eigen::Vector2d v_WBall = Eigen::Vector2d::Zero();    ///< [m/s], W
  Eigen::Vector3d w_WBall = Eigen::Vector3d::Zero();    ///< its spin [rad/s], W (zero: taken as rolling)
  Eigen::Vector2d p_WAim = Eigen::Vector2d::Zero();     ///< where the ball should go [m], W
  bool lining_up = false;                               ///< the last step lined up or touched
  /// A kick (FootstepKickDef): the touch strikes the ball this far [m] by the
  /// kick's law, from a stance foot beside it (empty: a dribble's touch).
  std::optional<double> kick_travel;
};

/// The step planned for it.
struct DribbleStep {
  enum class Kind { kTouch, kLineUp, kApproach };
  Kind kind = Kind::kApproach;
  FootstepTarget footstep;          ///< where the swing ankle lands
  std::optional<SwingTouch> touch;  ///< the toe's pass through the ball, if this step plays it
  double toe_speed = 0.0;           ///< commanded toe speed of the touch [m/s] (0: no touch)
  double direction = 0.0;           ///< the heading the ball is played along [rad]
};

class FootstepDribble {
 public:
  FootstepDribble(const FootstepDribbleDef& def, const BallParams& ball) : def_(def), ball_(ball) {}
  /// With a kick's law and bounds, for situations that ask for a kick.
  FootstepDribble(const FootstepDribbleDef& def, const FootstepKickDef& kick, const BallParams& ball)
      : def_(def), kick_(kick), ball_(ball) {}

  DribbleStep plan(const DribbleSituation& s) const;

  /// Ball travel from a touch at toe speed `v_toe` to rest, by the launch law [m].
  double travel_for_toe_speed(double v_toe) const;
  /// The toe speed (within toe_speed_range) whose touch sends the ball `travel` [m].
  double toe_speed_for_travel(double travel) const;
  /// The toe speed of a strike that sends the ball `travel` [m] by the kick's
  /// law (FootstepKickDef::travel_by_toe_speed), within its speeds.
  double kick_toe_speed_for_travel(double travel) const;

 private:
  /// A step's bounds: forward [least, most] and outward [least, most] [m].
  struct Bounds {
    Eigen::Vector2d forward, outward;
    double last_length = 0.0;  ///< the step that just ended, forward [m]
  };
  Bounds bounds(const DribbleSituation& s, double max_forward) const;
  /// Whether the step that just ended was a step on the spot.
  bool standing(const Bounds& b) const;
  /// The landing nearest `p_WWanted` within `b`, in the frame of the stance yaw plus half of `turn`.
  Eigen::Vector2d within(const Eigen::Vector2d& p_WWanted, const DribbleSituation& s, double turn,
                         const Bounds& b) const;
  /// The landing `forward` ahead and `outward` to the swing side, in the frame of the stance yaw plus half of `turn` [m].
  Eigen::Vector2d landing_at(const DribbleSituation& s, double turn, double forward, double outward) const;
  /// Where the ball will be in `t` [s] [m], W: sliding, then rolling (slide_deceleration).
  Eigen::Vector2d predict(const DribbleSituation& s, double t) const;
  /// A turn toward `heading` [rad], at most max_turn.
  double turn_toward(double heading, const DribbleSituation& s) const;
  /// How far the ball lies outside the sole with its ankle at `p_WAnkle`,
  /// turned `yaw`, grown by foot_clearance and the ball's radius [m]
  /// (0 or less: the sole comes within foot_clearance of the ball).
  double sole_margin(const Eigen::Vector2d& p_WAnkle, double yaw, const Eigen::Vector2d& p_WBall) const;
  /// The least sole_margin on the swing's way to `p_WLanding` and there [m].
  double path_margin(const Eigen::Vector2d& p_WLanding, double yaw, const Eigen::Vector2d& p_WBall,
                     const DribbleSituation& s) const;
  /// How far `p_W` lies beyond the bounds `b`, along or across, whichever is more [m] (0 inside).
  double beyond_bounds(const Eigen::Vector2d& p_W, const DribbleSituation& s, double turn, const Bounds& b) const;
  /// The landing moved back along the foot (or, when the step cannot be that
  /// short, aside) until the sole keeps clear of the ball.
  Eigen::Vector2d clear_of_ball(const Eigen::Vector2d& p_WLanding, double yaw, const Eigen::Vector2d& p_WBall,
                                const DribbleSituation& s, const Bounds& b) const;
  /// Whether the sole meets the ball where it lands at `p_WLanding` or on its way there.
  bool path_hits(const Eigen::Vector2d& p_WLanding, double yaw, const Eigen::Vector2d& p_WBall,
                 const DribbleSituation& s) const;
  /// The landing within `b` nearest to `p_WCleared` (clear_of_ball's) whose
  /// sole keeps clear of the ball; when there is none, the one within the
  /// bounds with the most room if its sole stays off the ball
  /// (fallback_within_bounds), else `p_WCleared`.
  Eigen::Vector2d walkable(const Eigen::Vector2d& p_WCleared, double yaw, const Eigen::Vector2d& p_WBall,
                           const DribbleSituation& s, double turn, const Bounds& b) const;
  /// Stepping round to a point: the bounds, and the landing toward `p_WGoal`
  /// (with `back_first`, a step back comes before a step aside).
  Bounds round_bounds(const DribbleSituation& s) const;
  Eigen::Vector2d round_landing(const DribbleSituation& s, const Eigen::Vector2d& p_WGoal, double turn,
                                bool back_first, const Bounds& b) const;
  void touch(const Eigen::Vector2d& p_WBall, double direction, double v_toe, DribbleStep* out) const;
  /// The touch this foot can make, toward the aim as far as the foot turns,
  /// sending the ball `travel` [m] (softer for a farther ball); false when
  /// its landing is outside the step's bounds.
  bool try_touch(const DribbleSituation& s, const Eigen::Vector2d& p_WBallAtTouch, double off_aim, double travel,
                 double nominal_behind, DribbleStep* out) const;
  /// Lining up: the turn off the aim that heads the walker for the lane beside the ball's line [rad].
  double lane_steer(const DribbleSituation& s, const Eigen::Vector2d& p_WBall, double aim) const;
  void line_up(const DribbleSituation& s, double aim, double behind, DribbleStep* out) const;
  void approach(const DribbleSituation& s, const Eigen::Vector2d& p_WBall, double aim, DribbleStep* out) const;

  /// The touch's toe speed for `travel` [m]: a kick's or a dribble's.
  double toe_speed_for(double travel, const DribbleSituation& s) const;

  FootstepDribbleDef def_;
  FootstepKickDef kick_;
  BallParams ball_;
};

}  // namespace soccerbiped
