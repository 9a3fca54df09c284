#include "scene.hpp"

#include <cmath>

#include <fmt/format.h>

#include "soccerbiped/model/heading.hpp"

namespace soccerbiped::viewer {
namespace {

constexpr double kMinForce = 5.0;    // smaller contact forces get no arrow [N]
constexpr double kPushScale = 0.002; // push arrow length per newton [m/N]
constexpr double kContactDotRadius = 0.008;  // a penalty contact point's marker [m]

void add_rectangle(const Eigen::Vector2d& o, const Eigen::Vector2d& u, const Eigen::Vector2d& v, Scene* s) {
  // The three sides of a box standing on the goal line: o ± u/2 to o ± u/2 + v.
  const Eigen::Vector2d a = o - 0.5 * u, b = o + 0.5 * u;
  s->lines.push_back({a, a + v});
  s->lines.push_back({a + v, b + v});
  s->lines.push_back({b + v, b});
}

void add_arc(const Eigen::Vector2d& c, double r, double a0, double a1, Scene* s) {
  const int n = std::max(4, static_cast<int>(std::ceil(std::abs(a1 - a0) * r / 0.5)));
  for (int i = 0; i < n; ++i) {
    const double t0 = a0 + (a1 - a0) * i / n, t1 = a0 + (a1 - a0) * (i + 1) / n;
    s->lines.push_back({c + r * Eigen::Vector2d(std::cos(t0), std::sin(t0)),
                        c + r * Eigen::Vector2d(std::cos(t1), std::sin(t1))});
  }
}

int ankle_joint_of(const CharacterModel& m, FootSide side) {
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (m.bodies[m.joints[j].child].foot == side && m.bodies[m.joints[j].parent].foot == FootSide::kNone)
      return static_cast<int>(j);
  return -1;
}

}  // namespace

void add_field_markings(const Goal* goal, Scene* s) {
  if (!goal) {
    // Kick-off circle and halfway line through the start.
    s->lines.push_back({{0.0, -34.0}, {0.0, 34.0}});
    add_arc(Eigen::Vector2d::Zero(), 9.15, 0.0, 2.0 * M_PI, s);
    s->spots.push_back({Eigen::Vector2d::Zero(), 0.11});
    s->stripe_axis_W = Eigen::Vector2d::UnitX();
    s->stripe_origin_W = Eigen::Vector2d::Zero();
    return;
  }
  // Law 1 of the game: areas measured from the inside of the posts.
  const Eigen::Vector2d c = goal->center_W(), n = goal->normal_W(), l = goal->line_W();
  const double w = goal->width();
  s->lines.push_back({c - 34.0 * l, c + 34.0 * l});
  add_rectangle(c, (w + 11.0) * l, 5.5 * n, s);
  add_rectangle(c, (w + 33.0) * l, 16.5 * n, s);
  const Eigen::Vector2d spot = c + 11.0 * n;
  s->spots.push_back({spot, 0.11});
  // The arc outside the penalty area: where the 9.15 m circle is beyond 16.5 m.
  const double half = std::acos(5.5 / 9.15);
  const double facing = std::atan2(n.y(), n.x());
  add_arc(spot, 9.15, facing - half, facing + half, s);
  s->stripe_axis_W = n;
  s->stripe_origin_W = c;
}

std::vector<BodyPose> ghost_pose(const CharacterModel& m, const PoseTargets& targets, const CharacterState& state) {
  std::vector<BodyPose> out(m.bodies.size());
  const BodyState& pelvis = state.bodies[m.root];
  out[m.root] = {pelvis.p_WB, pelvis.q_WB};
  const Eigen::Quaterniond q_WC = heading_rotation(heading_of(pelvis.q_WB));
  // Parent-first joint order: the same pass as forward_kinematics, but each
  // target is a rotation (the controller's), not joint coordinates.
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const JointDef& joint = m.joints[j];
    const BodyPose& parent = out[joint.parent];
    BodyPose& child = out[joint.child];
    child.q_WB = targets.character_frame[j] ? q_WC * targets.q[j] : parent.q_WB * targets.q[j];
    child.q_WB.normalize();
    child.p_WB = parent.p_WB + parent.q_WB * joint.anchor_P - child.q_WB * joint.anchor_C;
  }
  return out;
}

Scene scene_from_run(ScenarioRun& run, const std::vector<Push>& pushes, const SceneOptions& o) {
  Scene s;
  const CharacterModel& m = run.model();
  const CharacterState& state = run.state();
  s.time = run.time();
  s.bodies.resize(m.bodies.size());
  for (std::size_t b = 0; b < m.bodies.size(); ++b) s.bodies[b] = {state.bodies[b].p_WB, state.bodies[b].q_WB};
  if (o.ghost) s.ghost = ghost_pose(m, run.walk_memory().pose, state);
  if (run.ball()) {
    const BallState ball = run.world().ball_state(*run.ball());
    s.ball = BodyPose{ball.p_WBl, ball.q_WBl};
    s.ball_radius = run.scenario().ball_params.radius;
  }
  if (const Goal* goal = run.goal()) s.goal_boxes = goal->colliders();
  add_field_markings(run.goal(), &s);
  if (const PenaltyGround* ground = run.penalty_ground()) {
    // The seed's contact points: lit where they touch, each with its own force.
    for (const PenaltyPoint& p : ground->points()) {
      const Eigen::Vector3d p_W = state.bodies[p.body].p_WB + state.bodies[p.body].q_WB * p.p_B;
      Solid dot;
      dot.p_W = p_W;
      dot.half_extents = Eigen::Vector3d::Constant(kContactDotRadius);
      dot.colour = p.memory.touching ? palette::kForce : palette::kMarker;
      s.solids.push_back(dot);
      if (o.forces && p.f_W.norm() >= kMinForce)
        s.arrows.push_back({p_W, p_W + o.force_scale * p.f_W, palette::kForce, 0.008});
    }
  } else if (o.forces) {
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      if (m.bodies[b].foot == FootSide::kNone) continue;
      const Eigen::Vector3d& f = state.bodies[b].contact.from_ground_W;
      if (f.norm() < kMinForce) continue;
      const Eigen::Vector3d from(state.bodies[b].p_WB.x(), state.bodies[b].p_WB.y(), 0.0);
      s.arrows.push_back({from, from + o.force_scale * f, palette::kForce, 0.018});
    }
  }
  int torso = m.body_index("torso");
  if (torso < 0) torso = m.root;
  auto add_push = [&](const Push& p) {
    if (s.time < p.start || s.time >= p.start + p.duration) return;
    const Eigen::Vector3d& at = state.bodies[torso].p_WB;
    s.arrows.push_back({at - kPushScale * p.force_W, at, palette::kPush, 0.02});
  };
  for (const Push& p : run.scenario().pushes) add_push(p);
  for (const Push& p : pushes) add_push(p);
  s.follow_W = state.p_WCom;
  std::string what = run.task() ? std::string(to_string(run.task()->phase())) : "walk";
  s.caption = fmt::format("t = {:.2f} s  {}  {:.2f} m/s", s.time, what, state.v_WCom.head<2>().norm());
  return s;
}

Scene scene_from_trace(const TraceSample& t, const CharacterModel& m, const Goal* goal, const SceneOptions& o) {
  Scene s;
  s.time = t.time;
  const Eigen::Quaterniond q_WC = heading_rotation(t.heading);
  // The pelvis proxy: the size of the pelvis's first sphere, above the COM at the pelvis's height.
  double pelvis_r = 0.12;
  for (const Shape& shape : m.bodies[m.root].shapes)
    if (shape.type == Shape::Type::kSphere) {
      pelvis_r = shape.radius;
      break;
    }
  Solid pelvis;
  pelvis.kind = Solid::Kind::kSphere;
  pelvis.p_W = Eigen::Vector3d(t.p_WCom.x(), t.p_WCom.y(), t.pelvis_z);
  pelvis.half_extents.x() = pelvis_r;
  pelvis.colour = palette::kBipedLeft;
  s.solids.push_back(pelvis);
  Solid com;
  com.p_W = t.p_WCom;
  com.half_extents.x() = 0.04;
  com.colour = palette::kMarker;
  s.solids.push_back(com);
  s.arrows.push_back({t.p_WCom, t.p_WCom + q_WC * Eigen::Vector3d(0.5, 0, 0), palette::kMarker, 0.015});
  // Feet: the model's foot box, flat, turned to the heading, its ankle joint at the traced ankle.
  const FootSide sides[2] = {FootSide::kLeft, FootSide::kRight};
  for (int k = 0; k < 2; ++k) {
    const int j = ankle_joint_of(m, sides[k]);
    if (j < 0) continue;
    const JointDef& ankle = m.joints[j];
    const BodyDef& foot = m.bodies[ankle.child];
    const Eigen::Vector3d p_WFoot = t.p_WAnkle[k] - q_WC * ankle.anchor_C;
    for (const Shape& shape : foot.shapes) {
      if (shape.type != Shape::Type::kBox) continue;
      Solid box;
      box.kind = Solid::Kind::kBox;
      box.p_W = p_WFoot + q_WC * shape.center_B;
      box.q_W = q_WC;
      box.half_extents = shape.half_extents;
      box.colour = k == 0 ? palette::kBipedLeft : palette::kBipedRight;
      s.solids.push_back(box);
    }
    if (o.forces && t.grf_z[k] > kMinForce) {
      const Eigen::Vector3d from(p_WFoot.x(), p_WFoot.y(), 0.0);
      s.arrows.push_back({from, from + Eigen::Vector3d(0, 0, o.force_scale * t.grf_z[k]), palette::kForce, 0.018});
    }
  }
  if (t.p_WBall) s.ball = BodyPose{*t.p_WBall, Eigen::Quaterniond::Identity()};
  if (goal) s.goal_boxes = goal->colliders();
  add_field_markings(goal, &s);
  s.follow_W = t.p_WCom;
  s.caption = fmt::format("replay t = {:.2f} s  {}", t.time, t.task);
  return s;
}

}  // namespace soccerbiped::viewer
