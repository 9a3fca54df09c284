#pragma once
/// @file
/// Contact forces on one body, split by what it touches.

#include <Eigen/Core>

namespace soccerbiped {

/// Total contact force on one body during the last step, by the kind of object
/// on the other side. [N], world frame. "other" is any other dynamic body
/// (another character) or a static box (goal posts).
/// What is on the other side of a contact.
enum class ContactPartner { kGround, kBall, kOther };

struct ContactForces {
  Eigen::Vector3d from_ground_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d from_ball_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d from_other_W = Eigen::Vector3d::Zero();
  bool touches_ground = false;
  bool touches_ball = false;
  bool touches_other = false;

  void clear() { *this = ContactForces{}; }

  /// Adds a contact force [N], W, from `partner`; `touching` sets its flag.
  void add(ContactPartner partner, const Eigen::Vector3d& f_W, bool touching = true) {
    switch (partner) {
      case ContactPartner::kGround:
        from_ground_W += f_W;
        touches_ground |= touching;
        break;
      case ContactPartner::kBall:
        from_ball_W += f_W;
        touches_ball |= touching;
        break;
      case ContactPartner::kOther:
        from_other_W += f_W;
        touches_other |= touching;
        break;
    }
  }
};

}  // namespace soccerbiped
