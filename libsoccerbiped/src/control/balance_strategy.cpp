#include "soccerbiped/control/balance_strategy.hpp"

#include "soccerbiped/control/capture_point_balance.hpp"
#include "soccerbiped/control/simbicon_balance.hpp"

namespace soccerbiped {

std::unique_ptr<BalanceStrategy> make_balance_strategy(const WalkControllerDef& def, const CharacterModel& model,
                                                       const LegJoints& legs, double dt) {
  switch (def.balance) {
    case BalanceStrategyKind::kCapturePoint:
      return std::make_unique<CapturePointBalance>(def.capture_point, model, legs, dt);
    case BalanceStrategyKind::kSimbicon: break;
  }
  return std::make_unique<SimbiconBalance>(def.footstep, legs);
}

}  // namespace soccerbiped
