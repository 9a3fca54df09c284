#include "soccerbiped/soccer/kick_step.hpp"

#include <algorithm>
#include <cmath>

namespace soccerbiped {
namespace {
double bump(double amplitude, double centre, double width, double phase) {
  const double u = (phase - centre) / width;
  return amplitude * std::exp(-u * u);
}
}  // namespace

void KickStep::begin(double strength) {
  strength_ = std::clamp(strength, 0.0, 1.5);
  stage_ = Stage::kSwing;
}

SwingAdjust KickStep::adjust(double phase, double foot_error_y, double foot_error_rate_y) const {
  SwingAdjust a;
  a.wait_for_touchdown = true;
  a.torso_without_load = true;
  a.duration_scale = def_.duration_scale;
  if (stage_ == Stage::kFollowThrough) {
    // Walking targets with feedback, held firmly, so the foot lands near.
    a.hip_gain_scale = def_.post_hip_gain_scale;
    a.knee_gain_scale = def_.post_knee_gain_scale;
    return a;
  }
  a.hip_pitch = strength_ * bump(def_.hip_bump, def_.hip_bump_phase, def_.hip_bump_width, phase);
  a.knee = strength_ * bump(def_.knee_bump, def_.knee_bump_phase, def_.knee_bump_width, phase);
  if (phase > def_.knee_snap_phase) a.knee_max = def_.knee_snap_max;
  a.knee_gain_scale = def_.kick_knee_gain_scale;
  a.hip_roll = std::clamp(def_.aim_gain * (foot_error_y + def_.aim_lead * foot_error_rate_y), -def_.aim_limit, def_.aim_limit);
  return a;
}

bool KickStep::observe_contact(bool leg_touches_ball) {
  if (stage_ == Stage::kSwing && leg_touches_ball) stage_ = Stage::kContact;
  if (stage_ == Stage::kContact && !leg_touches_ball) {
    stage_ = Stage::kFollowThrough;
    return true;
  }
  return false;
}

double kick_strength_for_distance(const KickDef& def, double distance_commanded, double com_speed) {
  const double distance = distance_commanded * std::exp(-def.distance_speed_gain * (com_speed - def.reference_speed));
  const auto& t = def.strength_by_distance;
  if (t.empty()) return 1.0;
  if (distance <= t.front().x()) return t.front().y();
  for (std::size_t i = 1; i < t.size(); ++i)
    if (distance <= t[i].x()) {
      const double u = (distance - t[i - 1].x()) / (t[i].x() - t[i - 1].x());
      return t[i - 1].y() + u * (t[i].y() - t[i - 1].y());
    }
  return t.back().y();
}

}  // namespace soccerbiped
