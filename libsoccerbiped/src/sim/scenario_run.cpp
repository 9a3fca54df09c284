#include "soccerbiped/sim/scenario_run.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "soccerbiped/control/walk_controller_loader.hpp"
#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/sim/fall_detector.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/world/engine_error.hpp"

namespace soccerbiped {
namespace {

constexpr double kBallClearance = 0.35;  // a ball released nearer the biped's centre is inside it [m]
constexpr double kSamplePeriod = 0.1;    // the report's samples [s]
constexpr double kTracePeriod = 0.005;   // the CSV trace's rows [s]

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "", "cannot open file for reading");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The walk controller the scenario asks for, its gains scaled and learning set.
WalkControllerDef walk_controller_for(const Scenario& sc, const CharacterModel& model) {
  WalkControllerDef def = sc.controller ? *sc.controller : default_walk_controller(model);
  for (JointGainsDef& g : def.joint_gains) {
    g.gains.kp *= sc.gain_scale;
    g.gains.kd *= sc.gain_scale;
  }
  def.root_gains.gains.kp *= sc.gain_scale;
  def.root_gains.gains.kd *= sc.gain_scale;
  if (sc.fel) def.fel.enabled = *sc.fel;
  return def;
}

BallState released(const BallRelease& release, const BallParams& params) {
  BallState b;
  b.p_WBl = Eigen::Vector3d(release.p_W.x(), release.p_W.y(), params.radius);
  b.v_WBl = Eigen::Vector3d(release.v_W.x(), release.v_W.y(), 0.0);
  b.w_WBl = rolling_angular_velocity(b.v_WBl, params.radius);
  return b;
}

}  // namespace

ScenarioRun::ScenarioRun(const Scenario& sc, const BackendRegistry& backends) : sc_(sc) {
  validate_scenario(sc_);
  try {
    build_walker(backends);
  } catch (const EngineError& e) {  // the engine refused the character as given
    throw DataError("simulation", "set-up",
                    fmt::format("the physics engine stopped on the character ({}); a mass, inertia, shape, axis or "
                                "pose far out of range?", e.what()));
  }
  if (sc_.ball) {
    const double gap = (sc_.ball->p_W - p_WComStart_.head<2>()).norm();
    if (gap < kBallClearance)
      throw DataError("--ball", "", fmt::format("the ball at ({:.3g}, {:.3g}) is inside the biped ({:.2f} m from its "
                                                "centre; release it at least {} m away)",
                                                sc_.ball->p_W.x(), sc_.ball->p_W.y(), gap, kBallClearance));
  }
  if (sc_.goal) place_goal();
  if (sc_.ball) add_ball();
  if (sc_.skill != ScenarioSkill::kWalk) start_task();
  if (!sc_.trace_path.empty()) trace_.emplace(sc_.trace_path, model_, controller_->legs());
  const std::int64_t ticks = std::llround(sc_.duration / sc_.dt);
  walk_recorder_ = WalkRecorder(std::max<std::int64_t>(1, std::llround(kSamplePeriod / sc_.dt)), sc_.tracking_window_start);
  trace_every_ = std::max<std::int64_t>(1, std::llround(kTracePeriod / sc_.dt));
  termination_.emplace(ticks, sc_.stop_on_fall, sc_.linger);
  wall_start_ = std::chrono::steady_clock::now();
}

ScenarioRun::~ScenarioRun() = default;

void ScenarioRun::build_walker(const BackendRegistry& backends) {
  model_ = sc_.character.bodies.empty() ? default_character() : sc_.character;
  WalkControllerDef def = walk_controller_for(sc_, model_);
  WorldConfig config = sc_.world;
  config.seed = sc_.seed;
  world_ = backends.create(sc_.backend, config);
  CharacterPose pose = model_.default_pose;
  pose.v_W = sc_.initial_velocity_W;
  character_ = world_->add_character(model_, pose);
  if (sc_.contact == ContactModel::kPenalty) penalty_.emplace(world_.get(), character_, model_);
  std::optional<double> plan_speed;
  if (def.balance == BalanceStrategyKind::kCapturePoint) plan_speed = def.capture_point.plan_speed;
  schedule_.emplace(sc_, def.steering.default_speed, plan_speed);
  controller_ = std::make_unique<WalkController>(model_, std::move(def), sc_.dt);
  walk_ = controller_->initial_memory();
  warnings_ = controller_->warnings();
  if (penalty_)
    for (std::string& w : penalty_stability_warnings(model_, sc_.dt)) warnings_.push_back(std::move(w));
  if (!sc_.fel_load_path.empty()) {
    if (!controller_->def().fel.enabled) throw DataError("--fel-load", sc_.fel_load_path, "feedback error learning is off");
    walk_.fel.learner.load_json(read_file(sc_.fel_load_path), sc_.fel_load_path);
  }
  torso_ = model_.body_index("torso");
  if (torso_ < 0) torso_ = model_.root;
  state_.resize_for(model_);
  world_->read_character_state(character_, &state_);
  p_WComStart_ = state_.p_WCom;
  tau_.assign(model_.joints.size(), Eigen::Vector3d::Zero());
}

void ScenarioRun::place_goal() {
  const Eigen::Vector2d p_start = p_WComStart_.head<2>();
  goal_.emplace(*sc_.goal, sc_.ball ? sc_.ball->p_W : p_start);
  if (sc_.ball) {
    const double front = goal_->distance_in_front(sc_.ball->p_W);
    const double along = goal_->along_line(sc_.ball->p_W);
    if (front < sc_.ball_params.radius + 0.2 && std::abs(along) < 0.5 * goal_->width() + 0.3)
      throw DataError("--ball", "", fmt::format("the ball at ({:.3g}, {:.3g}) is inside or on the goal mouth at "
                                                "({:.3g}, {:.3g}); release it in front of the goal",
                                                sc_.ball->p_W.x(), sc_.ball->p_W.y(), sc_.goal->center_W.x(),
                                                sc_.goal->center_W.y()));
  }
  if ((p_start - goal_->center_W()).norm() < 0.5 * goal_->width() + 0.5 && goal_->distance_in_front(p_start) < 0.5)
    throw DataError("--goal", "", "the biped starts inside the goal");
  for (const StaticBox& box : goal_->colliders()) world_->add_static_box(box);
  goal_recorder_.emplace(*goal_);
}

void ScenarioRun::add_ball() {
  ball_ = world_->add_ball(sc_.ball_params, released(*sc_.ball, sc_.ball_params));
  ball_recorder_.emplace(world_->ball_state(*ball_).p_WBl);
}

void ScenarioRun::start_task() {
  const bool kick = sc_.skill == ScenarioSkill::kKick;
  SoccerControllerDef sdef = sc_.soccer ? *sc_.soccer : kick ? default_kick_controller() : default_dribble_controller();
  const Eigen::Vector2d target = goal_ ? goal_->center_W() : *sc_.kick_target_W;
  task_.emplace(model_, std::move(sdef), kick ? SoccerSkill::kKick : SoccerSkill::kDribble, sc_.ball_params, target,
                sc_.kick_distance);
  if (!goal_) task_->single_kick();
  if (goal_) task_->aim_in_mouth(AimWindow{goal_->center_W(), goal_->line_W(), 0.5 * goal_->width()});
  kick_recorder_.emplace(sc_.kick_distance);
}

double ScenarioRun::time() const { return world_->time(); }

void ScenarioRun::push(const Eigen::Vector3d& force_W, double duration) {
  live_pushes_.push_back({world_->time(), duration, force_W});
}

void ScenarioRun::release_ball(const BallRelease& release) {
  const BallState b = released(release, sc_.ball_params);
  if (ball_) {
    world_->set_ball_state(*ball_, b);
  } else {
    ball_ = world_->add_ball(sc_.ball_params, b);
    ball_recorder_.emplace(b.p_WBl);
  }
}

void ScenarioRun::step() {
  if (finished_) return;
  const double t = static_cast<double>(tick_) * sc_.dt;
  BallState ball;
  if (ball_) ball = world_->ball_state(*ball_);
  const WalkCommand command = next_command(t, ball);
  controller_->compute(state_, command, walk_, tau_.data());
  world_->add_joint_torques(character_, tau_.data(), static_cast<int>(tau_.size()));
  apply_pushes(t);
  if (penalty_) penalty_->apply(state_);
  try {
    world_->step(sc_.dt);
  } catch (const EngineError& e) {
    end_as_blown_up(t + sc_.dt, fmt::format("the physics blew up: the engine stopped ({})", e.what()));
    return;
  }
  world_->read_character_state(character_, &state_);
  if (penalty_) penalty_->report_into(&state_);
  ++tick_;
  const double now = world_->time();
  if (ball_) ball = world_->ball_state(*ball_);
  record(t, now, ball_ ? &ball : nullptr);
  check_end(now, ball_ ? &ball : nullptr);
  if (finished_) wall_at_finish_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

WalkCommand ScenarioRun::next_command(double t, const BallState& ball) {
  if (task_) return task_->update(state_, ball, gait());
  return schedule_->command(t, gait(), schedule_state_);
}

void ScenarioRun::apply_pushes(double t) {
  for (const std::vector<Push>* pushes : {&sc_.pushes, &live_pushes_})
    for (const Push& p : *pushes)
      if (t >= p.start && t < p.start + p.duration) world_->add_body_force(character_, torso_, p.force_W);
}

void ScenarioRun::record(double t, double now, const BallState* ball) {
  const GaitStatus status = gait();
  walk_recorder_.record(tick_, t, now, state_, heading_of(state_.bodies[model_.root].q_WB), status,
                        walk_.tracking_error_sq, ball);
  if (ball) {
    const bool before_goal = !goal_recorder_ || !goal_recorder_->report().scored;
    ball_recorder_->record(now, *ball, state_.p_WCom, before_goal);
    if (goal_recorder_ && goal_recorder_->record(now, *ball) && task_) task_->finish();
    if (task_) kick_recorder_->record(now, *ball, *task_);
  }
  if (trace_ && tick_ % trace_every_ == 0) trace_->write(now, state_, status, ball, task_ ? &*task_ : nullptr);
}

void ScenarioRun::end_as_blown_up(double now, const std::string& what) {
  const DataError error("simulation", fmt::format("t = {:.4f} s", now),
                        what + "; a character, push, gain or time step far out of range?");
  if (sc_.blow_up_is_error) throw error;
  simulation_error_ = error.what();
  finished_ = true;
  wall_at_finish_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

void ScenarioRun::check_end(double now, const BallState* ball) {
  // A blown-up engine state is not an outcome: say so instead of reporting a fall.
  const FallCheck fall = check_fall(model_, state_);
  if (const std::optional<std::string> blown = termination_->blow_up(model_, state_, fall, ball)) {
    walk_recorder_.drop_sample_at(now);  // taken this tick: noise
    end_as_blown_up(now, "the physics blew up: " + *blown);
    return;
  }
  if (fall.fell && !fell_) {
    fell_ = true;
    fall_time_ = now;
    fall_reason_ = fall.reason;
  }
  finished_ = termination_->update(tick_, now, fall, soccer_outcome());
}

std::optional<SoccerOutcome> ScenarioRun::soccer_outcome() const {
  if (!task_) return std::nullopt;
  SoccerOutcome o;
  o.dribble = task_->skill() == SoccerSkill::kDribble;
  o.scored = goal_recorder_ && goal_recorder_->report().scored;
  o.crossed = goal_recorder_ && goal_recorder_->report().crossing.has_value();
  o.kick_contact_time = kick_recorder_->kick_contact_time();
  o.ball_at_rest = kick_recorder_->ball_rest_time().has_value();
  o.may_kick_again = task_->may_kick_again();
  return o;
}

void ScenarioRun::save_fel(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw DataError("--fel-save", path, "cannot open file for writing");
  out << walk_.fel.learner.to_json() << "\n";
  out.flush();
  if (!out) throw DataError("--fel-save", path, "could not write the tables (disk full?)");
}

void ScenarioRun::flush_trace() {
  if (trace_) trace_->flush();
}

ScenarioReport ScenarioRun::report() const {
  ScenarioReport r;
  r.scenario = sc_.name;
  r.backend = sc_.backend;
  r.contact = contact_model_name(sc_.contact);
  r.seed = sc_.seed;
  r.dt = sc_.dt;
  r.warnings = warnings_;
  r.sim_time = world_->time();
  r.steps = world_->steps();
  r.wall_time = wall_at_finish_ ? *wall_at_finish_
                                : std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  r.real_time_factor = r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0;
  r.fell = fell_;
  r.fall_time = fall_time_;
  r.fall_reason = fall_reason_;
  r.simulation_error = simulation_error_;
  r.samples = walk_recorder_.samples();
  r.footsteps = walk_recorder_.footsteps();
  // After a blow-up the state is noise: end where the last 10 Hz sample was.
  const WalkSample* last_sane = r.simulation_error && !r.samples.empty() ? &r.samples.back() : nullptr;
  r.biped_start = p_WComStart_;
  r.biped_end = last_sane ? last_sane->p_WCom : state_.p_WCom;
  r.distance = (r.biped_end - r.biped_start).head<2>().norm();
  const double travel_time = last_sane ? last_sane->time : r.sim_time;
  r.mean_speed = travel_time > 0 ? r.distance / travel_time : 0.0;
  r.steps_taken = walk_.gait.steps_taken;
  r.final_heading = last_sane ? last_sane->heading : heading_of(state_.bodies[model_.root].q_WB);
  r.tracking_error_rms = walk_recorder_.tracking_error_rms();
  if (goal_recorder_) {
    r.goal = goal_recorder_->report();
    r.goal_def = sc_.goal;
    r.goal_normal_W = goal_->normal_W();
  }
  fill_ball_report(last_sane, r.sim_time, &r);
  if (task_) {
    r.re_approaches = task_->re_approaches();
    r.taps = task_->taps();
    r.unplanned_contacts = task_->unplanned_contacts();
    r.kick = kick_recorder_->kick();
    r.tap_launches = kick_recorder_->taps();
  }
  if (r.kick && kick_recorder_->kick_contact_time()) {
    const double contact = *kick_recorder_->kick_contact_time();
    int after = 0;
    for (const Footstep& f : r.footsteps)
      if (f.time > contact) ++after;
    r.kick->walking_after = !r.fell && r.sim_time >= contact + sc_.linger - 1e-9 && after >= 3;
  }
  r.success = task_succeeded(r) && !r.simulation_error;
  return r;
}

void ScenarioRun::fill_ball_report(const WalkSample* last_sane, double sim_time, ScenarioReport* r) const {
  if (!ball_recorder_) return;
  r->ball = ball_recorder_->report();
  BallReport& br = *r->ball;
  br.end = last_sane && last_sane->p_WBall ? *last_sane->p_WBall : world_->ball_state(*ball_).p_WBl;
  br.distance_travelled = (br.end - br.start).head<2>().norm();
  if (!br.first_touch_time) return;
  // Mean ball speed toward where it went, first touch → goal (or the end).
  const double t1 = r->goal && r->goal->time ? *r->goal->time : sim_time;
  const WalkSample* a = nullptr;
  const WalkSample* b = nullptr;
  for (const WalkSample& s : r->samples) {
    if (!s.p_WBall) continue;
    if (!a && s.time >= *br.first_touch_time) a = &s;
    if (s.time <= t1) b = &s;
  }
  if (!a || !b || b->time <= a->time) return;
  Eigen::Vector3d end = *b->p_WBall;
  double t_end = b->time;
  if (r->goal && r->goal->crossing && r->goal->time) {
    end = *r->goal->crossing;
    t_end = *r->goal->time;
  }
  br.mean_speed_after_first_touch = (end - *a->p_WBall).head<2>().norm() / (t_end - a->time);
}

bool ScenarioRun::task_succeeded(const ScenarioReport& r) const {
  switch (sc_.skill) {
    case ScenarioSkill::kWalk: return !r.fell;
    case ScenarioSkill::kDribble: return !r.fell && r.goal && r.goal->scored;
    case ScenarioSkill::kKick: {
      const bool kicked = !r.fell && r.kick && r.kick->walking_after && (!r.goal || r.goal->scored);
      // On an open field with a commanded distance, the ball must also stop within ±20% of it.
      if (!kicked || r.goal || !sc_.kick_distance) return kicked;
      return r.kick->rest_distance && std::abs(*r.kick->rest_distance - *sc_.kick_distance) <= 0.2 * *sc_.kick_distance;
    }
  }
  return false;
}

ScenarioReport run_scenario(const Scenario& scenario, const BackendRegistry& backends) {
  ScenarioRun run(scenario, backends);
  while (!run.finished()) run.step();
  run.flush_trace();
  if (!scenario.fel_save_path.empty()) run.save_fel(scenario.fel_save_path);
  return run.report();
}

}  // namespace soccerbiped
