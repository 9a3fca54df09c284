#pragma once
/// @file
/// SIMBICON's balance: linear feedback on the swing hip (and the
/// stance ankle) from the COM's place and velocity over the stance foot,
///   Δθ = c_d·clamp(d) + c_v·clamp(v − v_ref),
/// per sagittal and coronal plane of the heading frame. The landing point is
/// an outcome of that feedback; a requested footstep steers it with the
/// step's time (length) and a learned swing-hip roll (width), FootstepDef.

#include "soccerbiped/control/balance_strategy.hpp"

namespace soccerbiped {

class SimbiconBalance final : public BalanceStrategy {
 public:
  SimbiconBalance(const FootstepDef& footstep, const LegJoints& legs) : footstep_(footstep), legs_(legs) {}

  BalanceStrategyKind kind() const override { return BalanceStrategyKind::kSimbicon; }
  double feedback(const BalanceFeedbackDef& f, const BalanceInputs& in) const override;
  /// A requested footstep sets the step's time at its start:
  /// T = (L − d₀ − lead)/v from the COM's place d₀ and speed v then.
  double step_duration(const BalanceInputs& in, double scheduled, double skill_scale,
                       BalanceMemory& memory) const override;
  /// With a requested footstep: the learned width bias rolls the swing hip outward.
  void place_swing(const BalanceInputs& in, BalanceMemory& memory, PoseTargets* pose) const override;
  /// The landing lead, contact-time ratio, length model error and width bias.
  void touchdown(const CharacterState& state, const Touchdown& t, BalanceMemory& memory) const override;

 private:
  FootstepDef footstep_;
  LegJoints legs_;
};

}  // namespace soccerbiped
