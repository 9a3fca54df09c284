// The walk controller's stages without an engine: hand-made states from the
// state builder, hand-computed expectations.

#include <cmath>

#include <catch2/catch.hpp>

#include "soccerbiped/control/gait_fsm.hpp"
#include "soccerbiped/control/simbicon_balance.hpp"
#include "soccerbiped/control/target_pose.hpp"
#include "soccerbiped/control/walk_controller.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/heading.hpp"
#include "state_builder.hpp"

using namespace soccerbiped;
using soccerbiped::testing::StateBuilder;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kDt = 1.0 / 2000.0;

const CharacterModel& model() { return default_character(); }

WalkControllerDef walk_def() { return default_walk_controller(model()); }

// The default walk with its one state ending as asked.
WalkControllerDef walk_ending_on(GaitStateDef::Transition transition, double duration, double min_phase) {
  WalkControllerDef def = walk_def();
  def.states[0].transition = transition;
  def.states[0].duration = duration;
  def.states[0].min_phase = min_phase;
  return def;
}

// A state whose only trajectory is the swing hip: θ₀ about y plus the given feedback.
WalkControllerDef swing_hip_only(double theta0, const BalanceFeedbackDef& feedback) {
  WalkControllerDef def = walk_def();
  TrajectoryDef hip;
  hip.joint = "SWING_Hip";
  hip.frame = TrajectoryDef::Frame::kCharacter;
  ComponentDef c;
  c.axis = Vector3d::UnitY();
  c.angle = CatmullRomCurve({{0.0, theta0}, {1.0, theta0}});
  c.feedback = feedback;
  hip.components = {c};
  def.states[0].trajectories = {hip};
  return def;
}

// Balance inputs with the COM at d_C from the stance ankle, moving with v_C.
struct Inputs {
  CharacterState state = StateBuilder(model()).build();
  WalkCommand command;
  BalanceInputs make(const Vector3d& d_C, const Vector3d& v_C, double v_des, double v_lateral_ref,
                     Side stance = Side::kLeft) const {
    return BalanceInputs{state, command, stance, other(stance), 0.3, false, 0.15, Quaterniond::Identity(),
                         Quaterniond::Identity(), 0.0, Vector3d::Zero(), d_C, v_C, v_des, v_lateral_ref};
  }
};

double angle_about_y(const Quaterniond& q) { return 2.0 * std::atan2(q.y(), q.w()); }

}  // namespace

TEST_CASE("gait FSM: a timed state ends when its time is up, whatever the feet do") {
  const WalkControllerDef def = walk_ending_on(GaitStateDef::Transition::kTime, 0.3, 0.5);
  const GaitFsm fsm(def);
  GaitMemory m = fsm.initial_memory();
  int ticks = 0;
  while (!fsm.advance(m, kDt, 0.3, 500.0, false)) ++ticks;
  CHECK(ticks + 1 == 600);  // 0.3 s at 1/2000 s
  CHECK(m.step_time == Approx(0.3));
}

TEST_CASE("gait FSM: a contact state ends at swing-foot contact past min_phase, not before") {
  const WalkControllerDef def = walk_ending_on(GaitStateDef::Transition::kFootContact, 0.5, 0.5);
  const GaitFsm fsm(def);
  GaitMemory m = fsm.initial_memory();
  // Loaded before min_phase: no switch.
  for (int i = 0; i < 400; ++i) REQUIRE_FALSE(fsm.advance(m, kDt, 0.5, 100.0, false));
  CHECK(m.phase == Approx(0.4));
  // In the air past min_phase: no switch either.
  for (int i = 0; i < 200; ++i) REQUIRE_FALSE(fsm.advance(m, kDt, 0.5, 0.0, false));
  // A force below the contact threshold (20 N) is not a touch-down; one above it is.
  CHECK_FALSE(fsm.advance(m, kDt, 0.5, def.contact_force - 1.0, false));
  CHECK(fsm.advance(m, kDt, 0.5, def.contact_force + 1.0, false));
}

TEST_CASE("gait FSM: without contact a state ends at T, or at 1.5 T when it waits for touch-down") {
  const WalkControllerDef def = walk_ending_on(GaitStateDef::Transition::kFootContact, 0.5, 0.5);
  const GaitFsm fsm(def);
  auto ticks_to_end = [&](bool wait) {
    GaitMemory m = fsm.initial_memory();
    int n = 1;
    while (!fsm.advance(m, kDt, 0.5, 0.0, wait)) ++n;
    return n;
  };
  CHECK(ticks_to_end(false) == Approx(1000).margin(1));
  CHECK(ticks_to_end(true) == Approx(1500).margin(1));
}

TEST_CASE("gait FSM: the stance rule picks the next stance — the next state starts at phase 0") {
  WalkControllerDef def = walk_def();
  const GaitFsm fsm(def);
  GaitMemory m = fsm.initial_memory();
  CHECK(m.stance == Side::kLeft);
  CHECK(fsm.next_stance(m) == Side::kRight);  // "reverse"
  m.phase = 0.7;
  m.step_time = 0.35;
  fsm.enter_next(m, Side::kRight, Vector3d(1, 2, 0.9), 0.25);
  CHECK(m.stance == Side::kRight);
  CHECK(m.phase == 0.0);
  CHECK(m.step_time == 0.0);
  CHECK(m.p_WComStart == Vector3d(1, 2, 0.9));
  for (auto rule : {GaitStateDef::StanceRule::kSame, GaitStateDef::StanceRule::kLeft}) {
    def.states[0].stance = rule;
    CHECK(GaitFsm(def).next_stance(m) == (rule == GaitStateDef::StanceRule::kSame ? Side::kRight : Side::kLeft));
  }
}

TEST_CASE("SIMBICON feedback: theta = theta0 + cd*d + cv*(v - v_des), per plane, clamped") {
  const SimbiconBalance balance(FootstepDef{}, find_leg_joints(model(), "test"));
  const Inputs inputs;
  const BalanceInputs in = inputs.make({0.1, -0.05, 0}, {1.2, 0.3, 0}, 0.9, 0.1);
  BalanceFeedbackDef sagittal{BalanceFeedbackDef::Plane::kSagittal, 0.5, 0.2};
  CHECK(balance.feedback(sagittal, in) == Approx(0.5 * 0.1 + 0.2 * (1.2 - 0.9)));
  BalanceFeedbackDef coronal{BalanceFeedbackDef::Plane::kCoronal, 0.5, 0.2};
  CHECK(balance.feedback(coronal, in) == Approx(0.5 * -0.05 + 0.2 * (0.3 - 0.1)));
  // Against v, not v − v_des.
  sagittal.relative_to_desired_velocity = false;
  CHECK(balance.feedback(sagittal, in) == Approx(0.5 * 0.1 + 0.2 * 1.2));
  // Clamped inputs.
  sagittal.d_limit = 0.04;
  sagittal.v_limit = 0.5;
  CHECK(balance.feedback(sagittal, in) == Approx(0.5 * 0.04 + 0.2 * 0.5));
}

TEST_CASE("target pose: the swing hip's curve plus the strategy's feedback, mirrored in right stance") {
  const double theta0 = -0.3;
  const WalkControllerDef def = swing_hip_only(theta0, {BalanceFeedbackDef::Plane::kSagittal, -0.5, -0.2});
  const LegJoints legs = find_leg_joints(model(), "test");
  const TargetPose targets(model(), def, legs);
  const SimbiconBalance balance(def.footstep, legs);
  PoseTargets pose;
  pose.resize(static_cast<int>(model().joints.size()));
  const Inputs inputs;
  targets.evaluate(0, balance, inputs.make({0.08, 0, 0}, {1.1, 0, 0}, 0.9, 0.0), &pose);
  const int swing_hip = legs.hip_of(Side::kRight);
  CHECK(angle_about_y(pose.q[swing_hip]) == Approx(theta0 - 0.5 * 0.08 - 0.2 * (1.1 - 0.9)));
  CHECK(pose.character_frame[swing_hip]);
  CHECK(pose.q[legs.hip_of(Side::kLeft)].isApprox(Quaterniond::Identity()));  // untargeted: identity
  // Right stance: the left hip swings.
  targets.evaluate(0, balance, inputs.make({0.0, 0, 0}, {0.9, 0, 0}, 0.9, 0.0, Side::kRight), &pose);
  CHECK(angle_about_y(pose.q[legs.hip_of(Side::kLeft)]) == Approx(theta0));
}

TEST_CASE("swing-hip roll: a skill's roll about the heading x axis, and the footstep width bias outward") {
  const LegJoints legs = find_leg_joints(model(), "test");
  const WalkControllerDef def = walk_def();
  const TargetPose targets(model(), def, legs);
  PoseTargets pose;
  pose.resize(static_cast<int>(model().joints.size()));
  SwingAdjust a;
  a.hip_roll = 0.1;
  a.hip_gain_scale = GainScale{2.0, 3.0};
  targets.apply_skill(a, Side::kRight, &pose);
  const int hip = legs.hip_of(Side::kRight);
  CHECK(pose.q[hip].isApprox(Quaterniond(AngleAxisd(0.1, Vector3d::UnitX()))));
  CHECK(pose.gain_scale[hip].kp == 2.0);
  CHECK(pose.gain_scale[hip].kd == 3.0);

  // A requested footstep with a learned width bias of 3 cm rolls the swing
  // hip outward by 0.03 m over the leg's length: +x roll (foot left) for a left swing.
  const SimbiconBalance balance(def.footstep, legs);
  BalanceMemory memory;
  memory.simbicon.width_bias = 0.03;
  Inputs inputs;
  inputs.command.footstep_C = Eigen::Vector2d(0.4, 0.2);
  pose.reset();
  const BalanceInputs in = inputs.make({0, 0, 0}, {0, 0, 0}, 0.9, 0.0, Side::kRight);
  balance.place_swing(in, memory, &pose);
  const Quaterniond roll = pose.q[legs.hip_of(Side::kLeft)];
  CHECK(roll.isApprox(Quaterniond(AngleAxisd(0.03 / legs.length(Side::kLeft), Vector3d::UnitX()))));
  REQUIRE(memory.footstep_target_W);
  CHECK(memory.footstep_target_W->isApprox(Vector3d(0.4, 0.2, 0.0)));
}

TEST_CASE("servo bank: the PD the walk runs, per child axis, with its gain scale, strength and torque limit") {
  const WalkControllerDef def = walk_def();
  const LegJoints legs = find_leg_joints(model(), "test");
  const ServoBank servos(model(), def, legs, kDt);
  const int knee = legs.knee_of(Side::kLeft);
  const PdGains g = def.joint_gains[knee].gains;  // 450/45 (explicit PD)
  const ServoError small{Vector3d(0, 0.1, 0), Vector3d(0, 0.4, 0)};
  const Vector3d tau = servos.joint_torque(knee, small, Quaterniond::Identity(), GainScale{}, 1.0);
  CHECK(tau.y() == Approx(g.kp * 0.1 - g.kd * 0.4));
  CHECK(servos.joint_torque(knee, small, Quaterniond::Identity(), GainScale{2.0, 0.5}, 0.5).y() ==
        Approx(0.5 * (2.0 * g.kp * 0.1 - 0.5 * g.kd * 0.4)));
  // The axis scale (1, 1, 0.2) multiplies torque and limit alike; the limit is 600 N·m.
  const ServoError large{Vector3d(5.0, -5.0, 5.0), Vector3d::Zero()};
  const Vector3d clamped = servos.joint_torque(knee, large, Quaterniond::Identity(), GainScale{}, 1.0);
  const double limit = model().joints[knee].torque_limit[0];
  CHECK(clamped.x() == Approx(limit));
  CHECK(clamped.y() == Approx(-limit));
  CHECK(clamped.z() == Approx(0.2 * limit));
  // In the child frame: a child turned 90° about z sees the world's x as its −y.
  const Quaterniond q_WChild(AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  const Vector3d turned = servos.joint_torque(knee, ServoError{Vector3d(0.1, 0, 0), Vector3d::Zero()}, q_WChild,
                                              GainScale{}, 1.0);
  CHECK(turned.isApprox(Vector3d(g.kp * 0.1, 0, 0), 1e-12));
}

TEST_CASE("servo bank: the stable PD is the implicit law along each axis") {
  WalkControllerDef def = walk_def();
  def.pd_mode = PdMode::kStable;
  const LegJoints legs = find_leg_joints(model(), "test");
  const ServoBank servos(model(), def, legs, kDt);
  const int ankle = legs.ankle_of(Side::kLeft);
  const PdGains g{300.0, 30.0};
  const double inertia = servos.pivot_inertia(ankle, 1);
  const double expected = (300.0 * 0.2 - 30.0 * 1.5 - 300.0 * kDt * 1.5) / (1.0 + (30.0 + 300.0 * kDt) * kDt / inertia);
  CHECK(servos.axis_pd(ankle, 1, g, 0.2, 1.5) == Approx(expected));
}

TEST_CASE("virtual torso: the hips make the pelvis feel the torso torque, split by foot load") {
  const WalkControllerDef def = walk_def();
  const LegJoints legs = find_leg_joints(model(), "test");
  const ServoBank servos(model(), def, legs, kDt);
  const CharacterState state = StateBuilder(model()).build();
  std::vector<Vector3d> tau(model().joints.size(), Vector3d::Zero());
  const int waist = model().joint_index("pelvis_torso");
  tau[waist] = Vector3d(10.0, -20.0, 5.0);
  tau[legs.hip_of(Side::kRight)] = Vector3d(-30.0, 15.0, 0.0);  // the swing hip's own servo
  const Vector3d tau_root(40.0, 60.0, -8.0);
  servos.torso_through_hips(state, tau_root, Side::kLeft, 0.75, tau.data());
  // Every joint on the pelvis: −Σ τ = τ_root.
  Vector3d on_pelvis = Vector3d::Zero();
  for (std::size_t j = 0; j < model().joints.size(); ++j)
    if (model().joints[j].parent == model().root) on_pelvis -= tau[j];
  CHECK(on_pelvis.isApprox(tau_root, 1e-12));
  // The stance hip takes 3/4 of the make-up, the swing hip 1/4.
  const Vector3d makeup = -tau_root - Vector3d(10.0, -20.0, 5.0) - Vector3d(-30.0, 15.0, 0.0);
  CHECK(tau[legs.hip_of(Side::kLeft)].isApprox(0.75 * makeup, 1e-12));
  CHECK(tau[legs.hip_of(Side::kRight)].isApprox(Vector3d(-30.0, 15.0, 0.0) + 0.25 * makeup, 1e-12));
  // Each hip is then limited per thigh axis (600 N·m).
  std::fill(tau.begin(), tau.end(), Vector3d::Zero());
  servos.torso_through_hips(state, Vector3d(5000.0, 0.0, 0.0), Side::kLeft, 1.0, tau.data());
  CHECK(tau[legs.hip_of(Side::kLeft)].x() == Approx(-600.0));
}

TEST_CASE("virtual torso: with a sole twist radius the hips' yaw on a loaded leg is held within the sole's grip") {
  WalkControllerDef def = walk_def();
  def.sole_twist_radius = 0.03;
  const LegJoints legs = find_leg_joints(model(), "test");
  const ServoBank servos(model(), def, legs, kDt);
  // The left sole carries 800 N (grip ±24 N·m), the right is in the air.
  const CharacterState state = StateBuilder(model()).foot_force(Side::kLeft, 800.0).build();
  const Vector3d tau_root(40.0, 60.0, -100.0);
  std::vector<Vector3d> tau(model().joints.size(), Vector3d::Zero());
  servos.torso_through_hips(state, tau_root, Side::kLeft, 0.5, tau.data());
  // Each hip takes half of the make-up, 50 N·m of yaw: the loaded one is held
  // to its grip, the one in the air keeps it; roll and pitch are untouched.
  const Vector3d half = -0.5 * tau_root;
  const Vector3d& stance = tau[legs.hip_of(Side::kLeft)];
  const Vector3d& swing = tau[legs.hip_of(Side::kRight)];
  CHECK(stance.z() == Approx(0.03 * 800.0));
  CHECK(stance.head<2>().isApprox(half.head<2>(), 1e-12));
  CHECK(swing.isApprox(half, 1e-12));
  // Off (the default, and every shipped SIMBICON walk), the yaw is passed whole.
  const ServoBank unbounded(model(), walk_def(), legs, kDt);
  std::fill(tau.begin(), tau.end(), Vector3d::Zero());
  unbounded.torso_through_hips(state, tau_root, Side::kLeft, 0.5, tau.data());
  CHECK(tau[legs.hip_of(Side::kLeft)].z() == Approx(50.0));
}

TEST_CASE("walk controller: compute is const, its memory a snapshot — a touch-down swaps the stance") {
  const WalkController walk(model(), walk_def(), kDt);
  WalkMemory memory = walk.initial_memory();
  WalkCommand command;
  const CharacterState standing =
      StateBuilder(model()).velocity({0.4, 0.0, 0.0}).foot_force(Side::kLeft, 880.0).build();
  std::vector<Vector3d> tau(model().joints.size());
  for (int i = 0; i < 100; ++i) walk.compute(standing, command, memory, tau.data());
  // A copy of the memory replays the same ticks exactly.
  WalkMemory snapshot = memory;
  std::vector<Vector3d> tau_again(model().joints.size());
  walk.compute(standing, command, memory, tau.data());
  walk.compute(standing, command, snapshot, tau_again.data());
  for (std::size_t j = 0; j < tau.size(); ++j) CHECK(tau[j] == tau_again[j]);
  CHECK(memory.gait.phase == snapshot.gait.phase);
  // Past min_phase, the swing (right) foot touching down ends the step.
  const CharacterState landing = StateBuilder(model()).velocity({0.4, 0.0, 0.0}).foot_force(Side::kLeft, 440.0)
                                     .foot_force(Side::kRight, 440.0).build();
  while (memory.gait.phase < 0.5) walk.compute(standing, command, memory, tau.data());
  CHECK(walk.status(memory).steps_taken == 0);
  walk.compute(landing, command, memory, tau.data());
  const GaitStatus status = walk.status(memory);
  CHECK(status.steps_taken == 1);
  CHECK(status.stance == Side::kRight);
  CHECK(status.phase == 0.0);
  CHECK(status.last_footstep_W.isApprox(landing.joints[walk.legs().ankle_of(Side::kRight)].anchor_W));
}

TEST_CASE("walk controller: the heading reference turns toward the command at the file's rate") {
  const WalkController walk(model(), walk_def(), kDt);
  WalkMemory memory = walk.initial_memory();
  WalkCommand command;
  command.heading = 1.0;
  const CharacterState s = StateBuilder(model()).foot_force(Side::kLeft, 880.0).build();
  std::vector<Vector3d> tau(model().joints.size());
  for (int i = 0; i < 1000; ++i) walk.compute(s, command, memory, tau.data());  // 0.5 s
  CHECK(walk.status(memory).heading_reference == Approx(0.5 * walk.def().steering.heading_rate));
}

TEST_CASE("walk controller: a swing gain boost multiplies the swing hip's and knee's gains after the balance set them") {
  // On the footstep walk the strategy sets the swing's gains itself (place_swing),
  // so a boost applied any earlier would be lost.
  const CharacterModel feet = human_feet_character();
  const WalkControllerDef def = parse_walk_controller(capture_point_walk_controller_json(), "walk.json", feet);
  const WalkController walk(feet, def, kDt);
  const CharacterState s = StateBuilder(feet).velocity({0.4, 0.0, 0.0}).foot_force(Side::kLeft, 880.0).build();
  std::vector<Vector3d> tau(feet.joints.size());
  WalkMemory plain = walk.initial_memory(), boosted = walk.initial_memory();
  WalkCommand command;
  walk.compute(s, command, plain, tau.data());
  command.swing_gain_boost = 2.0;
  walk.compute(s, command, boosted, tau.data());
  const Side swing = walk.status(plain).swing;
  const LegJoints& legs = walk.legs();
  for (int j = 0; j < static_cast<int>(feet.joints.size()); ++j) {
    const bool boosts = j == legs.hip_of(swing) || j == legs.knee_of(swing);
    const double factor = boosts ? 2.0 : 1.0;
    INFO("joint " << feet.joints[j].name);
    CHECK(boosted.pose.gain_scale[j].kp == Approx(factor * plain.pose.gain_scale[j].kp));
    CHECK(boosted.pose.gain_scale[j].kd == Approx(factor * plain.pose.gain_scale[j].kd));
  }
  CHECK(plain.pose.gain_scale[legs.hip_of(swing)].kp == Approx(def.capture_point.swing_hip_gain_scale.kp));
}
