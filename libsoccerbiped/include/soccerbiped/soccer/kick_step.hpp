#pragma once
/// @file
/// One kick: a walking step reshaped into a strike.
/// The swing hip flexes further and the knee pre-flexes then snaps straight,
/// the step is shorter (a faster swing), the foot is aimed laterally at the
/// strike point and the knee is stiffened along its motion through contact.
/// The moment the ball leaves the foot the leg returns to its walking targets
/// with balance feedback and boosted gains, and the step may not end until the
/// foot is down.

#include <optional>

#include "soccerbiped/soccer/soccer_controller_def.hpp"
#include "soccerbiped/control/walk_command.hpp"

namespace soccerbiped {

class KickStep {
 public:
  enum class Stage { kIdle, kSwing, kContact, kFollowThrough };

  explicit KickStep(const KickDef& def) : def_(def) {}

  /// Starts a kick on the swing about to begin, with `strength` in [0, 1.5]
  /// scaling the hip and knee bumps.
  void begin(double strength);
  /// Swing changes for this tick. `phase` is the step phase; `foot_error_y` the
  /// strike point's lateral position minus the swing toe's, heading frame, + left [m].
  SwingAdjust adjust(double phase, double foot_error_y, double foot_error_rate_y = 0.0) const;
  /// Feed whether the kicking leg touches the ball this tick; returns true on
  /// the tick the contact ends (the ball has left the foot).
  bool observe_contact(bool leg_touches_ball);
  /// The step ended (touch-down): back to idle.
  void end() { stage_ = Stage::kIdle; }

  Stage stage() const { return stage_; }
  bool active() const { return stage_ != Stage::kIdle; }
  bool contacted() const { return stage_ == Stage::kContact || stage_ == Stage::kFollowThrough; }

 private:
  KickDef def_;
  Stage stage_ = Stage::kIdle;
  double strength_ = 1.0;
};

/// Strength for a commanded distance from def.strength_by_distance (linear
/// between points, held at the ends), for a walker whose COM moves at
/// `com_speed` [m/s] along the strike line as the kick step begins.
double kick_strength_for_distance(const KickDef& def, double distance, double com_speed);

}  // namespace soccerbiped
