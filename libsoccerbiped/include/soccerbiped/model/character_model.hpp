#pragma once
/// @file
/// The articulated character: bodies, joints, limits and default pose.
///
/// Frames. Every body frame B has its origin at the body's centre of mass and
/// is aligned with the world frame W when the character is in its *zero pose*
/// (all joint coordinates zero, root orientation identity). Body inertias are
/// principal moments about those axes. A joint's relative orientation q_PC is
/// the child's orientation in the parent's frame, R_WC = R_WP · R_PC; in the
/// zero pose it is the identity.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "soccerbiped/model/penalty_contact.hpp"
#include "soccerbiped/model/shape.hpp"

namespace soccerbiped {

enum class JointType { kBall, kUniversal, kHinge };

/// Which foot a body belongs to; feet and toes may touch the ground without
/// that counting as a fall.
enum class FootSide { kNone, kLeft, kRight };

struct BodyDef {
  std::string name;
  double mass = 0.0;                                   ///< [kg]
  Eigen::Vector3d inertia_B = Eigen::Vector3d::Zero();  ///< principal moments about the COM, axes of B [kg·m²]
  std::vector<Shape> shapes;                           ///< collision geometry in B
  FootSide foot = FootSide::kNone;
  /// Where the penalty contact model (--contact penalty) touches the ground:
  /// points of this body's shapes [m], B — the seed's front and back of the
  /// feet. Empty for bodies that keep the engine's ground contact.
  std::vector<Eigen::Vector3d> contact_points_B;
};

/// A joint between a parent and a child body.
///
/// Axes are unit vectors expressed in the common body frame of the zero pose.
/// - Hinge: `axes[0]`, one DOF. Coordinate θ: R_PC = R(axes[0], θ).
/// - Universal: `axes[0]` is fixed in the parent, `axes[1]` in the child
///   (perpendicular), two DOF: R_PC = R(axes[0], θ0) · R(axes[1], θ1).
/// - Ball: `axes[0]` is the swing axis (fixed in the parent), `axes[2]` the
///   twist axis (fixed in the child), `axes[1]` = axes[2] × axes[0]; three DOF.
///   The limits bound the Euler angles of R_PC = R(a0, θ0) · R(a1, θ1) · R(a2, θ2).
///
/// Torque sign. A joint torque τ (world frame) acts +τ on the child and −τ on
/// the parent; a positive torque about an axis accelerates the child's
/// coordinate about that axis in the positive (right-hand) sense.
struct JointDef {
  std::string name;
  JointType type = JointType::kHinge;
  int parent = -1;                                          ///< body index
  int child = -1;                                           ///< body index
  Eigen::Vector3d anchor_P = Eigen::Vector3d::Zero();       ///< joint point in the parent frame [m]
  Eigen::Vector3d anchor_C = Eigen::Vector3d::Zero();       ///< joint point in the child frame [m]
  std::array<Eigen::Vector3d, 3> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                      Eigen::Vector3d::UnitZ()};
  std::array<double, 3> lower{-1e9, -1e9, -1e9};            ///< per coordinate [rad]
  std::array<double, 3> upper{1e9, 1e9, 1e9};               ///< per coordinate [rad]
  std::array<double, 3> torque_limit{1e4, 1e4, 1e4};       ///< per axis [N·m], used by controllers

  /// Number of rotational degrees of freedom: 3, 2 or 1.
  int dof() const;
};

/// Root pose, velocity and joint coordinates of a character.
struct CharacterPose {
  Eigen::Vector3d p_WR = Eigen::Vector3d::Zero();             ///< root COM position [m], W
  Eigen::Quaterniond q_WR = Eigen::Quaterniond::Identity();   ///< root orientation
  /// Initial velocity given to every body [m/s], W (the root's angular velocity is zero).
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  /// Per joint, model order: ball joints hold a rotation vector R_PC [rad] in the
  /// parent frame; universal joints (θ0, θ1, –); hinges (θ, –, –).
  std::vector<Eigen::Vector3d> joint_coordinates;
};

/// An immutable, validated character model. Build one with
/// `load_character_file`, `parse_character` or `default_character`.
struct CharacterModel {
  std::string name;
  std::vector<BodyDef> bodies;
  std::vector<JointDef> joints;   ///< ordered so that a joint's parent is the root or the child of an earlier joint
  int root = 0;                   ///< index of the root body (the pelvis)
  CharacterPose default_pose;
  /// The law at every contact point of every body (the file's "penalty_contact").
  PenaltyContactParams penalty_contact;

  double total_mass() const;
  /// Internal (joint) degrees of freedom; add 6 for the floating root.
  int internal_dof() const;
  /// Index of the named body or joint, or -1.
  int body_index(const std::string& name) const;
  int joint_index(const std::string& name) const;
  /// Index of the joint whose child is `body`, or -1 for the root.
  int parent_joint(int body) const;
  /// Whether any body has penalty contact points.
  bool has_contact_points() const;
  /// A pose with the root placed like the default pose and every joint at zero.
  CharacterPose zero_pose() const;
};

}  // namespace soccerbiped
