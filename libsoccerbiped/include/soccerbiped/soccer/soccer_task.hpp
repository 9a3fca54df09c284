#pragma once
/// @file
/// The task-level state machine shared by dribble and kick:
/// approach → dribble (or kick → recover) → re-approach when the ball gets
/// away → done. Each tick it turns the character, ball and gait state into a
/// WalkCommand (with swing changes for taps and kicks) for the walk controller.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "soccerbiped/soccer/aim_window.hpp"
#include "soccerbiped/model/ball.hpp"
#include "soccerbiped/soccer/ball_approach.hpp"
#include "soccerbiped/soccer/footstep_dribble.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "soccerbiped/model/character_state.hpp"
#include "soccerbiped/soccer/ball_contact.hpp"
#include "soccerbiped/soccer/kick_record.hpp"
#include "soccerbiped/soccer/kick_step.hpp"
#include "soccerbiped/soccer/soccer_controller_def.hpp"
#include "soccerbiped/soccer/strike_aim.hpp"
#include "soccerbiped/control/gait_status.hpp"
#include "soccerbiped/control/leg_joints.hpp"
#include "soccerbiped/control/walk_command.hpp"

namespace soccerbiped {

enum class SoccerSkill { kDribble, kKick };
enum class TaskPhase { kApproach, kDribble, kKick, kRecover, kDone };
const char* to_string(TaskPhase phase);

class SoccerTask {
 public:
  /// `target_W`: where the ball should go (the goal's aim point or an open-field
  /// target); `kick_distance`: the commanded ball travel for a kick [m] (empty:
  /// the distance to the target).
  SoccerTask(const CharacterModel& model, SoccerControllerDef def, SoccerSkill skill, const BallParams& ball,
             const Eigen::Vector2d& target_W, std::optional<double> kick_distance = std::nullopt);

  /// The command for this tick. `walk` is the status of the walk the command goes to.
  WalkCommand update(const CharacterState& character, const BallState& ball, const GaitStatus& walk);

  /// After a goal (or when the task is over otherwise): keep walking ahead, no more kicks.
  void finish() {
    phase_ = TaskPhase::kDone;
    finished_ = true;
  }
  /// A kick that left the ball short may still be followed by another.
  bool may_kick_again() const {
    return skill_ == SoccerSkill::kKick && !finished_ && static_cast<int>(kicks_.size()) < def_.kick.attempts;
  }
  /// On an open field the one kick is the measurement: no second attempt.
  void single_kick() { def_.kick.attempts = 1; }
  /// A dribble into a goal: aim at the part of the mouth the walker lines up
  /// with (DribbleDef::aim_in_mouth) instead of the fixed target.
  /// The margins come from the skill's DribbleDef.
  void aim_in_mouth(const AimWindow& mouth) {
    mouth_ = mouth;
    mouth_->margin = def_.dribble.aim_margin;
    mouth_->angle_margin = def_.dribble.aim_angle_margin;
  }

  TaskPhase phase() const { return phase_; }
  SoccerSkill skill() const { return skill_; }
  int re_approaches() const { return re_approaches_; }
  int taps() const { return taps_; }
  const std::vector<KickRecord>& kicks() const { return kicks_; }
  /// Every foot–ball contact no kick, tap or touch planned, in order.
  const std::vector<BallContact>& unplanned_contacts() const { return unplanned_contacts_; }
  /// True from the tick a kick's ball contact ends.
  bool kicked() const { return kicked_; }
  const ApproachOutput& approach() const { return approach_; }
  const SoccerControllerDef& def() const { return def_; }

 private:
  // The steps of update().
  void retarget(const CharacterState& s, const BallState& ball);
  void on_touchdown(const CharacterState& s, const BallState& ball, const GaitStatus& walk);
  void advance_after_step(const BallState& ball, const GaitStatus& walk);
  double next_step_length(const CharacterState& s, const GaitStatus& walk);
  void plan_step(const CharacterState& s, const BallState& ball, const GaitStatus& walk, double next_step);
  void start_kick(const CharacterState& s, const BallState& ball, const GaitStatus& walk);
  double stride_scale_for(double ahead, double next_step, Side swing, const CharacterState& s) const;
  void observe_contact(const CharacterState& s, const BallState& ball, const GaitStatus& walk,
                       const Eigen::Vector2d& left);
  /// Whether a contact of `leg` now is one a kick, tap or touch planned.
  bool contact_planned(Side leg, const GaitStatus& walk) const;
  void update_dribble_phase();
  bool footstep_dribble() const { return skill_ == SoccerSkill::kDribble && def_.footstep_dribble.enabled; }
  /// The kick on placed feet (FootstepKickDef), planned by the footstep dribble's planner.
  bool footstep_kick() const {
    return skill_ == SoccerSkill::kKick && def_.footstep_kick.enabled && def_.footstep_dribble.enabled;
  }
  bool footstep_plans() const { return footstep_dribble() || footstep_kick(); }
  /// How far the footstep kick sends the ball [m]: the commanded distance, or past the goal.
  double kick_travel(const BallState& ball) const;
  void advance_footstep_kick(const BallState& ball);
  /// The planned footstep (and touch) of this step, as a walk command.
  void footstep_command(const CharacterState& s, const GaitStatus& walk, WalkCommand* c) const;
  void plan_dribble_step(const CharacterState& s, const BallState& ball, const GaitStatus& walk);
  void observe_touch(const CharacterState& s, const BallState& ball, const GaitStatus& walk);
  WalkCommand command(const CharacterState& s, const BallState& ball, const GaitStatus& walk,
                      const Eigen::Vector2d& left) const;
  SwingAdjust walking_swing(const CharacterState& s, const BallState& ball, const GaitStatus& walk,
                            const Eigen::Vector2d& left) const;
  bool leg_touches_ball(const CharacterState& s, Side leg) const;
  double lane_offset() const;
  Side kick_leg(const ApproachOutput& a, const CharacterState& s) const;

  CharacterModel model_;
  SoccerControllerDef def_;
  SoccerSkill skill_;
  BallParams ball_;
  Eigen::Vector2d target_W_;
  std::optional<AimWindow> mouth_;
  std::optional<double> kick_distance_;
  LegJoints legs_;
  BallApproach approach_ctl_;
  KickStep kick_;
  FootstepDribble footsteps_;
  std::optional<DribbleStep> dribble_step_;  ///< this step's plan (footstep dribble)
  std::optional<DribbleStep::Kind> dribble_step_kind_;
  ApproachOutput approach_;
  TaskPhase phase_ = TaskPhase::kApproach;
  std::array<std::vector<int>, 2> leg_bodies_;  ///< shank, foot, toes by side
  std::array<int, 2> toe_body_{-1, -1};
  int last_steps_ = -1;
  double stride_scale_ = 1.0;      ///< duration scale of this step (kick: stride adjustment)
  double step_length_ = 0.45;      ///< running estimate of one step's length [m] (KickDef::initial_step_length)
  double step_time_ = 0.0;         ///< duration of the last step [s]
  double last_touchdown_time_ = -1.0;
  std::optional<Eigen::Vector2d> last_stance_ankle_W_;
  int recover_steps_left_ = 0;
  bool tap_this_step_ = false;
  double boost_until_ = -1.0;
  double touch_boost_until_ = -1.0;  // the footstep dribble's swing gain boost after a contact [s]
  bool touching_ = false;
  std::array<bool, 2> leg_touching_{false, false};  ///< by side, the tick before
  std::array<double, 2> leg_last_contact_{-1.0, -1.0};  ///< by side, the last tick touching the ball [s]
  std::vector<BallContact> unplanned_contacts_;
  bool kicked_ = false;
  bool finished_ = false;
  int re_approaches_ = 0;
  int taps_ = 0;
  std::optional<double> done_heading_;
  std::vector<KickRecord> kicks_;
};

}  // namespace soccerbiped
