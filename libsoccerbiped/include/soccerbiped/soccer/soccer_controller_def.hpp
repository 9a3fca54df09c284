#pragma once
/// @file
/// The soccer skills' parameters as data (controllers/dribble.json and
/// controllers/kick.json): ball approach, dribble and kick. The defaults here
/// are the shipped files' (approach and kick: kick.json; dribble:
/// dribble.json), and the shipped files name every field (both checked by a
/// unit test), so a file of one's own need only name what it changes.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/control/walk_command.hpp"

namespace soccerbiped {

/// Walking to a point behind the ball on the line ball → target, then along it.
struct ApproachDef {
  double speed = 0.9;              ///< walking speed far from the ball [m/s]
  double near_speed = 0.9;         ///< speed within near_distance of the ball [m/s]
  double near_distance = 1.5;      ///< [m]
  /// The COM path runs this far to the left of the ball's line (+ = left of
  /// the direction of play) [m]: it puts the ball in one foot's lane.
  double lane_offset = 0.0;
  double behind_distance = 1.0;    ///< the approach point behind the ball [m]
  double side_clearance = 0.7;     ///< how wide to pass a ball to get behind it [m]
  /// Within this cross-track error [m], plus tolerance_growth per m of
  /// distance behind the ball, the walker is on the line and corrects by side-stepping.
  double on_line_tolerance = 0.3;
  double tolerance_growth = 0.3;   ///< [m/m]
  /// Behind the ball means along < −(behind_margin + behind_slope·max(0, |cross| − behind_deadband)) [m]:
  /// far enough back for the cross-track error left to be closed before the ball.
  double behind_margin = 0.3, behind_slope = 1.2, behind_deadband = 0.15;
  double facing_tolerance = 0.7;   ///< facing along the line: heading error below this [rad]
  double aligned_behind = 0.05;    ///< aligned (a kick may start) only this far behind the ball or more [m]
  double max_cross_speed = 0.4;    ///< on the line only while the cross-track speed is below this [m/s]
  double lateral_gain = 0.8;       ///< sideways speed per metre of cross-track error [1/s]
  double max_lateral_speed = 0.35; ///< [m/s]
  /// Sideways speed per m/s of cross-track velocity (damping) [1].
  double lateral_damping = 0.6;
  double heading_gain = 0.3;       ///< heading offset per metre of cross-track error [rad/m]
  double max_heading_offset = 0.15; ///< [rad]
  /// Off the line: steer by the cross-track error predicted this far ahead [s]
  /// (the walk turns at a bounded rate), steer_gain rad per m, at most max_steer_offset.
  double steer_lookahead = 1.2, steer_gain = 0.7, max_steer_offset = 0.8;
  /// Level with the ball: pass it side_clearance to the side and this far behind it [m].
  double pass_behind = 0.3;
  /// Going round, a ball within avoid_ahead [m] ahead and avoid_width [m] of the
  /// walker's line turns it away by avoid_turn [rad].
  double avoid_ahead = 1.2, avoid_width = 0.5, avoid_turn = 0.8;
  double intercept_speed = 0.8;    ///< walker speed assumed when predicting a rolling ball [m/s]
  /// Turning first: the speed falls linearly from full at a heading error of
  /// turn_slow.x() to turn_speed at turn_slow.y() [rad], so a walker facing
  /// away turns near the spot instead of on a wide arc past the line.
  Eigen::Vector2d turn_slow{0.5, 1.2};
  double turn_speed = 0.3;         ///< [m/s]
  /// Within this distance of the ball and off the lane by more than
  /// stop_cross_error [m], walk on the spot, face along the line and side-step
  /// (0: never): a walker that turns no tighter than ~1 m cannot loop round a ball at its feet.
  double stop_distance = 0.0;
  double stop_cross_error = 0.2;
  double stop_lateral_speed = 0.5;  ///< [m/s]
  /// The stop applies only this far behind the ball or more, and within stop_max_cross of its line [m].
  double stop_behind = 0.15, stop_max_cross = 1.2;
};

/// Dribbling: walking through the ball along the line toward the goal.
struct DribbleDef {
  double speed = 0.9;              ///< [m/s]
  /// A tap: the swing that meets the ball is shortened and its foot aimed
  /// along the line. Armed at touch-down when the ball is this far ahead of
  /// the new stance ankle [m] and within lateral_window of the swing foot's lane.
  bool tap = true;
  /// Taps are gentle kicks: the kick step of the "kick" section at this
  /// strength, aimed at the goal, started with the kick's alignment gate and
  /// stride adjustment. Off: taps only shorten and aim the walking swing.
  bool kick_taps = true;
  double tap_strength = 0.2;
  Eigen::Vector2d tap_window{0.1, 0.4};
  double tap_lateral_window = 0.12;  ///< [m]
  double tap_duration_scale = 0.95;
  /// The tap's lateral aim: swing hip roll per metre of toe-to-ball lateral error, and its limit [rad].
  double tap_aim_gain = 3.0, tap_aim_limit = 0.12;
  /// Swing hip and knee gains multiplied by this for boost_time after a touch.
  double boost_scale = 1.3;
  double boost_time = 0.1;         ///< [s]
  /// Ball farther than this from the COM, or behind it: approach again [m].
  double lost_distance = 1.2;
  /// Aim anywhere in the goal mouth the walker lines up with (see
  /// aim_window.hpp), keeping aim_margin [m] plus aim_angle_margin per metre
  /// of distance clear of the posts. Off: always the mouth's centre.
  bool aim_in_mouth = true;
  double aim_margin = 0.5;
  double aim_angle_margin = 0.15;
  /// With the ball this close to the aim point in the goal [m], a tap is a
  /// shot: a kick planned for the distance, as the kick skill's (0: never).
  double finish_distance = 0.0;
};

/// The dribble on the footstep walk (`--balance capture-point`): at every
/// touch-down the next footstep is planned from the ball. A swing foot that can
/// reach it meets it with the toe at a chosen speed along the ball → aim line
/// (WalkCommand::swing_touch) and lands just behind where the ball was;
/// otherwise the steps line a foot up with the ball or walk to behind it
/// (footstep_dribble.hpp). Geometry for the human-feet character; lengths in
/// m, speeds in m/s. Experimental: controllers/dribble_footstep.json.
struct FootstepDribbleDef {
  bool enabled = false;            ///< off: the dribble's taps (DribbleDef) on the walk's own steps
  double speed = 0.7;              ///< walking speed while dribbling [m/s]
  int entry_steps = 2;             ///< the walk's own steps, straight on, before the first planned one
  /// The steps stay where the footstep walk is measured to land them: forward
  /// (stance ankle to landing, in the step's frame) within step_length_range,
  /// up to max_touch_length for a touch, changing by at most
  /// max_length_change a step (from about standing: up to start_step);
  /// sideways within width_range, changing by at most max_width_change [m].
  Eigen::Vector2d step_length_range{0.2, 0.45};
  double max_touch_length = 0.5, max_length_change = 0.08, start_step = 0.3;
  double step_width = 0.2;         ///< the lane spacing of the feet [m]
  Eigen::Vector2d width_range{0.12, 0.3};
  double max_width_change = 0.05;
  double max_turn = 0.15;          ///< the landing foot turns at most this a step while walking [rad]
  /// The sole from the ankle (heel behind, toe ahead, half width) and the
  /// clearance a landing that does not play the ball keeps from it [m].
  double foot_heel = 0.11, foot_toe = 0.23, foot_half_width = 0.06, foot_clearance = 0.04;
  /// At contact the toe body's centre is this far behind the ball's centre,
  /// at touch_height: the front of the toe meets the ball at its equator.
  double contact_offset = 0.145;
  double touch_height = 0.105;
  /// The swing ankle lands landing_offset − landing_follow·v_toe behind the
  /// ball's centre at contact (the foot moves on after the touch) [m], [s].
  double landing_offset = 0.34, landing_follow = 0.108;
  /// When the toe meets the ball, as a share of the planned step time.
  double touch_share = 0.55;
  /// The touch's launch law (measured): the ball leaves at launch_gain·v_toe +
  /// launch_offset, slides with backspin for slide_time [s], then rolls at
  /// rolling_share·launch + rolling_offset.
  double launch_gain = 1.23, launch_offset = -0.04;
  double slide_time = 0.25, rolling_share = 0.49, rolling_offset = -0.05;
  Eigen::Vector2d toe_speed_range{0.6, 1.8};
  /// How far a touch sends the ball: travel_strides strides of two steps of
  /// stride_share of the longest step, less travel_correction times how much
  /// farther than that the touching foot has to reach [m].
  double travel_strides = 0.75, stride_share = 0.9, travel_correction = 0.5;
  /// For a ball nearer than that the touch is harder by travel_correction_near
  /// times how much nearer (0: no harder than a stride's touch).
  double travel_correction_near = 0.5;
  /// The touch's direction stays within this of the stance foot's yaw [rad].
  double max_direction = 0.4;
  /// Behind the ball by line_behind or more and on its line (|cross| <
  /// line_tolerance + line_growth·(distance behind) [m]), facing within
  /// facing_tolerance of the aim [rad]: the steps line a foot up with it.
  double line_behind = 0.4, line_tolerance = 0.35, line_growth = 0.3, facing_tolerance = 0.7;
  /// Once lining up (or touching), the walker keeps at it while within
  /// line_keep times those tolerances (and line_behind / line_keep behind):
  /// dropping out at the edge sent it round the ball again (1: no hysteresis).
  double line_keep = 1.0;
  /// Lining up, the walker heads for the lane beside the ball's line: the
  /// aim turned by atan(lane error / line_steer distance), at most
  /// max_line_steer [m], [rad] (0: it faces the aim and only its widths
  /// move it across, ~2 cm a step).
  double line_steer = 0.0, max_line_steer = 0.4;
  /// Lining up while the heading still to turn exceeds line_turn_slow [rad],
  /// the step along the line shrinks by line_turn_slow / that turn: a ball
  /// near and off to the side is not passed before the walker faces its
  /// line (0: full steps while it turns).
  double line_turn_slow = 0.0;
  /// The ball may still slide after a touch: its velocity runs at this
  /// deceleration [m/s²] to the rolling velocity its spin gives
  /// (predict_sliding_ball) where the planner predicts it (0: taken as
  /// rolling). The shipped 3 is what ODE and MuJoCo measure after a touch;
  /// taken as rolling, a just-touched ball was predicted ~0.4 m too far, and
  /// on MuJoCo the walker stepped into it (experiments.md, 2026-12-25 noon).
  double slide_deceleration = 0.0;
  /// Lining up from standing, a foot may step back up to line_back [m] and
  /// change the width within round_width_range: with the ball at its toes it
  /// makes room to touch it (0: it keeps the walking bounds and may step on
  /// the spot for ever, its feet straddling the ball).
  double line_back = 0.0;
  /// From standing, a touch whose landing lies beyond the step's bounds is
  /// softened (down to the least toe speed) until it lands within them: a
  /// close ball is touched rather than stepped round. (Walking, softening
  /// made reaches for a ball that had got ahead, and the toe missed it.)
  bool soften_to_fit = false;
  /// A touch whose landing lies at most touch_fit [m] beyond the step's
  /// bounds (along or across) still plays the ball, landing at the nearest
  /// point within them: refused by a centimetre, the step lined up instead
  /// and had to clear a ball in its own lane by a wide step (0: refused).
  double touch_fit = 0.0;
  /// When no landing within the bounds keeps the sole clear of the ball, the
  /// one within them with the most room, if its sole keeps off the ball
  /// itself (true); else, or with false, the clear landing outside the
  /// bounds (steps up to 0.5 m wide, which the walk does not land).
  bool fallback_within_bounds = false;
  /// Otherwise it walks straight to behind_distance behind the ball on its
  /// line — first to side_pass aside of that, on its side, while it is less
  /// than behind_distance − side_pass_switch behind the ball — arriving
  /// within arrive_distance [m]. Off the way by more than turn_in_place
  /// [rad] it stops and turns on the spot, spot_turn a step once its steps
  /// are at most spot_length long (the footstep walk turns on the spot, not
  /// tighter than ~2 m while walking) [rad], [m], until it is within
  /// turn_resume of the way [rad].
  double behind_distance = 1.0, side_pass = 0.8, side_pass_switch = 0.3, arrive_distance = 0.3;
  /// With side_pass_clearance > 0 the point beside comes first only when the
  /// straight way to the point behind passes the ball closer than this [m]
  /// (walking straight to a point, that way only clears further).
  double side_pass_clearance = 0.0;
  double turn_in_place = 0.5, spot_turn = 0.39, spot_length = 0.05, turn_resume = 0.15;
  /// Stepping round (opt-in: round_distance > 0). Within round_distance of
  /// that point [m] the walker faces the aim and steps round to it instead:
  /// the swing foot lands toward it with the step's width in
  /// round_width_range [m], at most round_back backward [m], and at most
  /// round_side_length ahead or back while it steps aside [m]. Behind the
  /// ball, the point is one lane beside its line, level with the walker but
  /// at least round_behind behind the ball [m], and the walker steps back
  /// before it steps aside. (footsteps-aside: the walk lands such steps from
  /// standing within 1 cm, but on ODE it falls in them after a fast stop;
  /// experiments.md.)
  double round_distance = 0.0, round_back = 0.15, round_side_length = 0.0, round_behind = 0.7;
  Eigen::Vector2d round_width_range{0.12, 0.3};
  /// Within shot_distance of the aim point a touch sends the ball past it by shot_extra [m].
  double shot_distance = 3.0, shot_extra = 1.5;
  /// For touch_boost_time after the foot meets the ball [s], the swing hip's
  /// and knee's gains are multiplied by touch_boost_scale (the seed's boost,
  /// for low gains: a soft swing the ball pushed back lands short; 1: none).
  double touch_boost_scale = 1.0, touch_boost_time = 0.0;
};

/// The kick on placed feet (the footstep walk, `--balance capture-point`):
/// the footstep dribble's planner lines the walker up behind the ball toward
/// the target, the stance foot lands beside the ball, and the swing foot
/// strikes it with a swing touch at the toe speed the measured law gives
/// for the distance, then lands past where the ball was. After it the walk's
/// own steps (KickDef::post_kick_steps, approach_speed) recover.
/// controllers/kick_footstep.json.
struct FootstepKickDef {
  bool enabled = false;  ///< off: a kick skill kicks with KickDef's reshaped walking step
  /// The measured law: the ball's travel from contact to rest [m] for a
  /// strike at toe speed v_toe [m/s], as [v_toe, travel] points, both
  /// rising, linear between them; the strike's toe speed stays within the
  /// table's first and last speeds.
  std::vector<Eigen::Vector2d> travel_by_toe_speed{{1.0, 1.0}, {3.0, 8.0}, {5.0, 20.0}};
  /// Toward a goal the ball is sent goal_extra [m] past the goal's centre
  /// (it still rolls at the line; an open-field kick is sent its distance).
  double goal_extra = 3.0;
  /// The strike step lands at most max_length [m] ahead of the stance
  /// ankle; a strike whose landing lies at most touch_fit [m] beyond the
  /// step's bounds still strikes, landing at the nearest point within them.
  double max_length = 0.45, touch_fit = 0.1;
  /// The wind-up (wind_up_time > 0): the swing ankle first goes wind_up_back
  /// [m] behind where it starts, along the strike, up to wind_up_height [m]
  /// above the ground, arriving at rest wind_up_time [s] into the step; the
  /// strike then accelerates from there (0: straight from the start).
  double wind_up_back = 0.0, wind_up_height = 0.15, wind_up_time = 0.0;
  /// It strikes along the aim only from a stance foot within max_off_aim
  /// [rad] of it (and FootstepDribbleDef::max_direction), else it lines up
  /// on; the striking foot lands turned to the aim (the ball leaves along
  /// the foot).
  double max_off_aim = 0.4;
};

/// Which leg kicks: a fixed one, or the one about to swing with the ball in its lane.
enum class KickLeg { kLeft, kRight, kAuto };

/// A kick: a walking step reshaped into a strike.
struct KickDef {
  KickLeg leg = KickLeg::kAuto;
  double approach_speed = 0.9;     ///< speed over the last metres [m/s]
  double slow_distance = 2.0;      ///< [m]
  /// The kick step starts at a touch-down that leaves the ball this far ahead
  /// of the new stance ankle [m], with the ball within lateral_window of the
  /// kicking foot's lane, rolling slower than max_ball_speed [m/s].
  Eigen::Vector2d window{0.12, 0.5};
  double lateral_window = 0.3;     ///< [m]
  double max_ball_speed = 0.5;     ///< [m/s]
  double duration_scale = 0.8;     ///< the kick step is this much shorter
  /// Swing hip flexion bump a·exp(−((φ−c)/w)²) (a < 0 flexes) and knee pre-flex bump.
  double hip_bump = -0.8, hip_bump_phase = 0.6, hip_bump_width = 0.2;
  double knee_bump = 0.8, knee_bump_phase = 0.45, knee_bump_width = 0.2;
  double knee_snap_phase = 0.5;    ///< from here the knee target is capped at knee_snap_max
  double knee_snap_max = 0.1;      ///< [rad]
  /// The swing knee's gains during the strike, on the walk's (1: the walk's 450/45 N·m/rad).
  GainScale kick_knee_gain_scale{1.0, 1.0};
  /// Coronal aim: hip roll per metre of foot-to-strike-point lateral error, and its limit.
  double aim_gain = 8.0, aim_limit = 0.35;
  /// Look-ahead of the aim [s]: the error aimed at is e + lead·de/dt, so the
  /// hip's lag does not leave the toe overshooting or short at contact.
  double aim_lead = 0.035;
  /// Lateral strike offset per radian of wanted deflection [m/rad] (strike the
  /// ball's right side to send it left): about 1/5.4 as measured on this biped (strike_aim.hpp).
  double strike_offset_per_rad = 0.18;
  double max_strike_offset = 0.04; ///< [m]
  /// How far inward of the foot's direction a centred strike sends the ball
  /// (a right foot sends it left) [rad]; the strike point corrects for it.
  double inward_launch_bias = 0.05;
  /// Stride adjustment: the steps before the kick are timed within
  /// stride_scale_range (duration scales) so a foot lands with the ball in
  /// the window, from stride_horizon [m] before the ball on.
  Eigen::Vector2d stride_scale_range{0.75, 1.25};
  double stride_horizon = 4.0;     ///< [m]
  /// It predicts the next step as this share of "current pace × last step
  /// time" (held in paced_step_range [m]) plus the rest of the running mean
  /// step length [0, 1].
  double paced_step_weight = 1.0;
  Eigen::Vector2d paced_step_range{0.2, 0.7};
  /// The running mean: steps of step_length_range [m] count, at this rate per step, from initial_step_length [m].
  Eigen::Vector2d step_length_range{0.15, 0.9};
  double step_length_rate = 0.3;
  double initial_step_length = 0.45;
  /// After the ball leaves the foot: plain walking targets with the swing hip's
  /// and knee's gains scaled so until touch-down (800/60 on the walk's 300/30
  /// hip, 600/40 on its 450/45 knee).
  GainScale post_hip_gain_scale{8.0 / 3.0, 2.0}, post_knee_gain_scale{4.0 / 3.0, 8.0 / 9.0};
  int post_kick_steps = 3;         ///< walking steps counted as recovery
  /// Kicks allowed: a ball that stops short of the goal (slower than
  /// rekick_ball_speed [m/s]) is approached and kicked again.
  int attempts = 3;
  double rekick_ball_speed = 0.2;
  /// The kick starts only this well aligned: |cross-track error| [m] and |heading error| [rad].
  double max_cross_error = 0.2, max_heading_error = 0.35;
  /// Commanded distance [m] → strength in [0, 1.5] scaling the bumps; a table,
  /// linear between points (calibrated: the ball's rest distance on both engines).
  std::vector<Eigen::Vector2d> strength_by_distance{
      {2.0, 0.1},   {2.69, 0.2},  {3.59, 0.3},  {4.74, 0.4},  {6.19, 0.5},  {8.0, 0.6},
      {10.21, 0.7}, {12.89, 0.8}, {16.09, 0.9}, {19.87, 1.0}, {24.27, 1.1}, {29.3, 1.2}};
  /// The same strength sends the ball farther when the walker comes in
  /// faster (measured on both engines: about 1.45 in log distance per m/s of COM speed). The
  /// table holds for `reference_speed` [m/s]; at COM speed v along the strike
  /// line the commanded distance is looked up as d·exp(−gain·(v − reference_speed)).
  double reference_speed = 1.0;
  double distance_speed_gain = 1.45;  ///< [1/(m/s)]; 0: no compensation
  /// Toward a goal the kick is planned for this many times the distance to
  /// it, so the ball still rolls briskly at the line.
  double goal_distance_factor = 2.1;
};

struct SoccerControllerDef {
  std::string name;
  std::string source;              ///< file the definition came from (for messages)
  ApproachDef approach;
  DribbleDef dribble;
  FootstepDribbleDef footstep_dribble;
  FootstepKickDef footstep_kick;
  KickDef kick;
};

}  // namespace soccerbiped
