#pragma once
// What one frame shows, independent of OpenGL: the biped's body poses (drawn
// with the model's collision shapes), the ghost target pose, the ball, the
// goal, arrows, the field lines, and for a replay the few things a trace
// holds. Built from a live ScenarioRun or from a trace sample.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "palette.hpp"
#include "soccerbiped/soccer/goal.hpp"
#include "soccerbiped/model/kinematics.hpp"
#include "soccerbiped/sim/scenario_run.hpp"
#include "trace_replay.hpp"

namespace soccerbiped::viewer {

struct Arrow {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero(), to_W = Eigen::Vector3d::Zero();  ///< [m], W
  Rgba colour;
  double radius = 0.015;  ///< shaft radius [m]
};

/// A box or sphere drawn as is (replay proxies, markers).
struct Solid {
  enum class Kind { kBox, kSphere } kind = Kind::kSphere;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.05);  ///< box [m]; a sphere uses x as radius
  Rgba colour;
};

/// A straight piece of a field line on the ground [m], W.
struct LineSegment {
  Eigen::Vector2d a_W, b_W;
};

/// A filled disc on the ground (the penalty and centre spots) [m], W.
struct Spot {
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();
  double radius = 0.11;
};

/// What to draw. Empty parts are not drawn.
struct Scene {
  double time = 0.0;                       ///< simulated (or trace) time [s]
  std::vector<BodyPose> bodies;            ///< the biped, model body order
  std::vector<BodyPose> ghost;             ///< the target pose, model body order
  std::optional<BodyPose> ball;            ///< centre and orientation
  double ball_radius = 0.11;               ///< [m]
  std::vector<StaticBox> goal_boxes;       ///< posts and crossbar
  std::vector<Arrow> arrows;               ///< foot forces, pushes, heading
  std::vector<Solid> solids;               ///< replay proxies
  std::vector<LineSegment> lines;          ///< field markings
  std::vector<Spot> spots;
  Eigen::Vector2d stripe_axis_W = Eigen::Vector2d::UnitX();  ///< mowing stripes run across this
  Eigen::Vector2d stripe_origin_W = Eigen::Vector2d::Zero();
  Eigen::Vector3d follow_W = Eigen::Vector3d::Zero();  ///< what the camera follows (the COM) [m], W
  std::string caption;                     ///< for the window title
};

struct SceneOptions {
  bool ghost = true;
  bool forces = true;
  double force_scale = 0.0008;  ///< arrow length per newton [m/N]
};

/// Field lines: with a goal, its goal line, goal area, penalty area, spot and
/// arc (laid out from the goal's facing); without one, a halfway line and
/// centre circle through the start.
void add_field_markings(const Goal* goal, Scene* scene);

/// The target pose of the walk controller: the root at the real pelvis pose,
/// every other body from its joint's target (relative to its parent, or in the
/// heading frame where the controller tracks it there).
std::vector<BodyPose> ghost_pose(const CharacterModel& model, const PoseTargets& targets, const CharacterState& state);

/// Steps `run` until its time reaches `time` (to within a quarter tick) or it
/// finishes: how the viewer (and its test) reaches the instant of a frame.
inline void advance_run_to(ScenarioRun& run, double time) {
  const double dt = run.scenario().dt;
  while (!run.finished() && run.time() < time - 0.25 * dt) run.step();
}

/// The scene of a live run; `pushes` are the viewer's own live pushes (the
/// scenario's scheduled ones are added from the run).
Scene scene_from_run(ScenarioRun& run, const std::vector<Push>& pushes, const SceneOptions& options);

/// The scene of a trace sample: a pelvis proxy at the COM (the trace keeps no
/// body poses), a heading arrow, both feet at their ankles, vertical foot
/// forces and the ball (without its spin: the trace has no orientation).
/// `goal`: the goal of the scenario the trace came from, if known.
Scene scene_from_trace(const TraceSample& sample, const CharacterModel& model, const Goal* goal,
                       const SceneOptions& options);

}  // namespace soccerbiped::viewer
