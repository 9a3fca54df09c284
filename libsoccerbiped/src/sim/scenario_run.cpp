#include "soccerbiped/sim/scenario_run.hpp"

#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "soccerbiped/model/character_loader.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/sim/fall_detector.hpp"
#include "soccerbiped/model/heading.hpp"
#include "soccerbiped/soccer/soccer_controller_loader.hpp"
#include "soccerbiped/control/walk_controller_loader.hpp"

namespace soccerbiped {
namespace {

constexpr double kTouchGap = 0.05;       // contacts closer than this are one touch [s]
constexpr double kRestSpeed = 0.05;      // a ball slower than this is at rest [m/s]
constexpr double kBallClearance = 0.35;  // a ball released nearer the biped's centre is inside it [m]

constexpr double kMaxFieldRadius = 1000.0;  // [m]
constexpr double kMaxBallSpeed = 100.0;  // past this a ball has blown up [m/s]

// Why the ball is not in a simulation any more, if it is not (the character's
// bodies are checked by check_fall).
std::optional<std::string> ball_blow_up(const BallState& ball) {
  if (!ball.p_WBl.allFinite() || !ball.v_WBl.allFinite()) return std::string("the ball has a non-finite state");
  if (ball.v_WBl.norm() > kMaxBallSpeed)
    return fmt::format("the ball moves at {:.3g} m/s (at most {} m/s)", ball.v_WBl.norm(), kMaxBallSpeed);
  return std::nullopt;
}

void validate(const WalkScenario& s) {
  if (!(s.dt > 0) || !std::isfinite(s.dt)) throw DataError("scenario", "dt", fmt::format("must be > 0, got {}", s.dt));
  if (!(s.duration > 0) || !std::isfinite(s.duration))
    throw DataError("scenario", "duration", fmt::format("must be > 0, got {}", s.duration));
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const Push& p = s.pushes[i];
    if (!std::isfinite(p.start) || p.start < 0 || !(p.duration > 0) || !std::isfinite(p.duration) ||
        !p.force_W.allFinite())
      throw DataError("scenario", fmt::format("pushes/{}", i),
                      "start must be >= 0, duration > 0 and the force finite");
  }
  if (s.speed && (!std::isfinite(*s.speed) || *s.speed < 0 || *s.speed > kMaxWalkSpeed))
    throw DataError("scenario", "speed", fmt::format("must be in [0, {}] m/s, got {}", kMaxWalkSpeed, *s.speed));
  const auto event_time = [](double time, const std::string& path) {
    if (!std::isfinite(time) || time < 0) throw DataError("scenario", path, fmt::format("time must be >= 0, got {}", time));
  };
  for (std::size_t i = 0; i < s.headings.size(); ++i) {
    event_time(s.headings[i].time, fmt::format("headings/{}", i));
    const double h = s.headings[i].heading;
    if (!(std::abs(h) <= kMaxHeading))
      throw DataError("scenario", fmt::format("headings/{}", i),
                      fmt::format("heading must be within ±{:.4g} rad (radians, not degrees), got {}", kMaxHeading, h));
  }
  for (std::size_t i = 0; i < s.speeds.size(); ++i) {
    event_time(s.speeds[i].time, fmt::format("speeds/{}", i));
    const double v = s.speeds[i].speed;
    if (!(v >= 0 && v <= kMaxWalkSpeed))
      throw DataError("scenario", fmt::format("speeds/{}", i), fmt::format("must be in [0, {}] m/s, got {}", kMaxWalkSpeed, v));
  }
  for (std::size_t i = 0; i < s.lateral_speeds.size(); ++i) {
    event_time(s.lateral_speeds[i].time, fmt::format("lateral_speeds/{}", i));
    const double v = s.lateral_speeds[i].lateral_speed;
    if (!(std::abs(v) <= kMaxLateralSpeed))
      throw DataError("scenario", fmt::format("lateral_speeds/{}", i),
                      fmt::format("must be in [-{0}, {0}] m/s, got {1}", kMaxLateralSpeed, v));
  }
  if (!(std::abs(s.command.heading) <= kMaxHeading))
    throw DataError("scenario", "heading",
                    fmt::format("must be within ±{:.4g} rad (radians, not degrees), got {}", kMaxHeading, s.command.heading));
  if (!(s.gain_scale > 0 && s.gain_scale <= kMaxGainScale))
    throw DataError("scenario", "gain_scale", fmt::format("must be in (0, {}], got {}", kMaxGainScale, s.gain_scale));
  if (s.ball && (!s.ball->p_W.allFinite() || !s.ball->v_W.allFinite()))
    throw DataError("--ball", "", "coordinates must be finite numbers");
  // Far beyond any field, positions lose the precision contact needs, and a
  // goal 20 m from a ball at 1e308 m would sit on the ball.
  const auto on_field = [](const Eigen::Vector2d& p_W) { return p_W.norm() <= kMaxFieldRadius; };
  if (s.ball && !on_field(s.ball->p_W))
    throw DataError("--ball", "", fmt::format("({:.3g}, {:.3g}) m is off any field (at most {} m from the origin)",
                                              s.ball->p_W.x(), s.ball->p_W.y(), kMaxFieldRadius));
  if (s.goal && s.goal->center_W.allFinite() && !on_field(s.goal->center_W))
    throw DataError("--goal", "", fmt::format("({:.3g}, {:.3g}) m is off any field (at most {} m from the origin)",
                                              s.goal->center_W.x(), s.goal->center_W.y(), kMaxFieldRadius));
  if (s.kick_target_W && s.kick_target_W->allFinite() && !on_field(*s.kick_target_W))
    throw DataError("--target", "", fmt::format("({:.3g}, {:.3g}) m is off any field (at most {} m from the origin)",
                                                s.kick_target_W->x(), s.kick_target_W->y(), kMaxFieldRadius));
  if (s.ball && s.ball->v_W.norm() > 30.0)
    throw DataError("--ball", "", fmt::format("speed {:.3g} m/s is not a ball on a field (at most 30)", s.ball->v_W.norm()));
  if (s.kick_target_W && !s.kick_target_W->allFinite()) throw DataError("--target", "", "must be finite");
  if (s.kick_distance && (!(*s.kick_distance > 0) || !std::isfinite(*s.kick_distance) || *s.kick_distance > 60))
    throw DataError("--distance", "", fmt::format("must be in (0, 60] m, got {}", *s.kick_distance));
  if (s.skill != ScenarioSkill::kWalk && !s.ball)
    throw DataError("scenario", "ball", "a dribble or kick needs a ball");
  if (s.skill == ScenarioSkill::kDribble && !s.goal) throw DataError("scenario", "goal", "a dribble needs a goal");
  if (s.skill == ScenarioSkill::kKick && !s.goal && !s.kick_target_W)
    throw DataError("scenario", "goal", "a kick needs a goal or a target");
  if (!(s.linger >= 0) || !std::isfinite(s.linger)) throw DataError("scenario", "linger", "must be >= 0");
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "", "cannot open file for reading");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

ScenarioRun::ScenarioRun(const WalkScenario& sc, const BackendRegistry& backends) : sc_(sc) {
  validate(sc_);
  model_ = sc_.character.bodies.empty() ? default_character() : sc_.character;
  WalkControllerDef def = sc_.controller ? *sc_.controller : default_walk_controller(model_);
  for (JointGainsDef& g : def.joint_gains) {
    g.gains.kp *= sc_.gain_scale;
    g.gains.kd *= sc_.gain_scale;
  }
  def.root_gains.gains.kp *= sc_.gain_scale;
  def.root_gains.gains.kd *= sc_.gain_scale;
  if (sc_.fel) def.fel.enabled = *sc_.fel;
  WorldConfig config = sc_.world;
  config.seed = sc_.seed;

  world_ = backends.create(sc_.backend, config);
  CharacterPose pose = model_.default_pose;
  pose.v_W = sc_.initial_velocity_W;
  character_ = world_->add_character(model_, pose);
  command_ = sc_.command;
  command_.speed = sc_.speed ? *sc_.speed : def.steering.default_speed;
  controller_ = std::make_unique<WalkController>(model_, std::move(def), sc_.dt);
  walk_ = controller_->initial_memory();
  if (!sc_.fel_load_path.empty()) {
    if (!controller_->def().fel.enabled) throw DataError("--fel-load", sc_.fel_load_path, "feedback error learning is off");
    walk_.fel.learner.load_json(read_file(sc_.fel_load_path), sc_.fel_load_path);
  }
  torso_ = model_.body_index("torso");
  if (torso_ < 0) torso_ = model_.root;

  state_.resize_for(model_);
  world_->read_character_state(character_, &state_);
  const Eigen::Vector2d p_start = state_.p_WCom.head<2>();

  // The soccer world: ball, goal, the task.
  if (sc_.ball) {
    const double gap = (sc_.ball->p_W - p_start).norm();
    if (gap < kBallClearance)
      throw DataError("--ball", "", fmt::format("the ball at ({:.3g}, {:.3g}) is inside the biped ({:.2f} m from its "
                                                "centre; release it at least {} m away)",
                                                sc_.ball->p_W.x(), sc_.ball->p_W.y(), gap, kBallClearance));
  }
  if (sc_.goal) {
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
    judge_.emplace(*goal_);
  }
  if (sc_.ball) {
    BallState b;
    b.p_WBl = Eigen::Vector3d(sc_.ball->p_W.x(), sc_.ball->p_W.y(), sc_.ball_params.radius);
    b.v_WBl = Eigen::Vector3d(sc_.ball->v_W.x(), sc_.ball->v_W.y(), 0.0);
    b.w_WBl = rolling_angular_velocity(b.v_WBl, sc_.ball_params.radius);
    ball_ = world_->add_ball(sc_.ball_params, b);
  }
  if (sc_.skill != ScenarioSkill::kWalk) {
    const bool kick = sc_.skill == ScenarioSkill::kKick;
    SoccerControllerDef sdef = sc_.soccer ? *sc_.soccer : kick ? default_kick_controller() : default_dribble_controller();
    const Eigen::Vector2d target = goal_ ? goal_->center_W() : *sc_.kick_target_W;
    task_.emplace(model_, std::move(sdef), kick ? SoccerSkill::kKick : SoccerSkill::kDribble, sc_.ball_params, target,
                  sc_.kick_distance);
    if (!goal_) task_->single_kick();
    if (goal_) task_->aim_in_mouth(AimWindow{goal_->center_W(), goal_->line_W(), 0.5 * goal_->width()});
  }

  r_.scenario = sc_.name;
  r_.backend = sc_.backend;
  r_.seed = sc_.seed;
  r_.dt = sc_.dt;
  r_.warnings = controller_->warnings();
  r_.biped_start = state_.p_WCom;
  if (ball_) {
    r_.ball.emplace();
    r_.ball->start = world_->ball_state(*ball_).p_WBl;
  }
  if (goal_) {
    r_.goal.emplace();
    r_.goal_def = sc_.goal;
    r_.goal_normal_W = goal_->normal_W();
  }

  if (!sc_.trace_path.empty()) {
    trace_.open(sc_.trace_path);
    if (!trace_) throw DataError("--trace", sc_.trace_path, "cannot open file for writing");
    trace_ << "time,com_x,com_y,com_z,vcom_x,vcom_y,vcom_z,heading,heading_ref,stance,phase,pelvis_z,"
              "grf_left_z,grf_right_z,ball_x,ball_y,ball_z,task,lankle_x,lankle_y,lankle_z,rankle_x,rankle_y,rankle_z,along,cross,on_line\n";
  }
  tau_.assign(model_.joints.size(), Eigen::Vector3d::Zero());
  n_steps_ = static_cast<std::int64_t>(std::llround(sc_.duration / sc_.dt));
  sample_every_ = std::max<std::int64_t>(1, std::llround(0.1 / sc_.dt));
  trace_every_ = std::max<std::int64_t>(1, std::llround(0.005 / sc_.dt));
  wall_start_ = std::chrono::steady_clock::now();
}

ScenarioRun::~ScenarioRun() = default;

double ScenarioRun::time() const { return world_->time(); }

void ScenarioRun::push(const Eigen::Vector3d& force_W, double duration) {
  live_pushes_.push_back({world_->time(), duration, force_W});
}

void ScenarioRun::release_ball(const BallRelease& release) {
  BallState b;
  b.p_WBl = Eigen::Vector3d(release.p_W.x(), release.p_W.y(), sc_.ball_params.radius);
  b.v_WBl = Eigen::Vector3d(release.v_W.x(), release.v_W.y(), 0.0);
  b.w_WBl = rolling_angular_velocity(b.v_WBl, sc_.ball_params.radius);
  if (ball_) {
    world_->set_ball_state(*ball_, b);
  } else {
    ball_ = world_->add_ball(sc_.ball_params, b);
    r_.ball.emplace();
    r_.ball->start = b.p_WBl;
  }
}

void ScenarioRun::step() {
  if (finished_) return;
  const double t = static_cast<double>(i_) * sc_.dt;
  BallState ball;
  if (ball_) ball = world_->ball_state(*ball_);

  if (task_) {
    command_ = task_->update(state_, ball, controller_->status(walk_));
  } else {
    while (next_heading_ < sc_.headings.size() && sc_.headings[next_heading_].time <= t)
      command_.heading = sc_.headings[next_heading_++].heading;
    while (next_speed_ < sc_.speeds.size() && sc_.speeds[next_speed_].time <= t)
      command_.speed = sc_.speeds[next_speed_++].speed;
    while (next_lateral_ < sc_.lateral_speeds.size() && sc_.lateral_speeds[next_lateral_].time <= t)
      command_.lateral_speed = sc_.lateral_speeds[next_lateral_++].lateral_speed;
    if (!plan_started_ && !sc_.footstep_plan.empty() && t >= sc_.footstep_plan_start && walk_.gait.phase < 0.05 &&
        walk_.gait.steps_taken > 0)
      plan_started_ = true;  // begin at the start of a step
    if (plan_started_) {
      if (next_footstep_ < sc_.footstep_plan.size()) {
        const Eigen::Vector2d& f = sc_.footstep_plan[next_footstep_];
        const double outward = walk_.gait.stance == Side::kLeft ? -1.0 : 1.0;  // swing side
        command_.footstep_C = Eigen::Vector2d(f.x(), outward * f.y());
      } else {
        command_.footstep_C.reset();
      }
    }
  }
  controller_->compute(state_, command_, walk_, tau_.data());
  world_->add_joint_torques(character_, tau_.data(), static_cast<int>(tau_.size()));
  for (const Push& p : sc_.pushes)
    if (t >= p.start && t < p.start + p.duration) world_->add_body_force(character_, torso_, p.force_W);
  for (const Push& p : live_pushes_)
    if (t >= p.start && t < p.start + p.duration) world_->add_body_force(character_, torso_, p.force_W);
  world_->step(sc_.dt);
  world_->read_character_state(character_, &state_);
  ++i_;
  const double now = world_->time();
  if (t >= sc_.tracking_window_start) {
    tracking_sum_ += walk_.tracking_error_sq;
    ++tracking_n_;
  }
  if (walk_.gait.steps_taken != last_steps_taken_) {
    last_steps_taken_ = walk_.gait.steps_taken;
    r_.footsteps.push_back({now, static_cast<int>(walk_.gait.stance), walk_.gait.last_footstep_W,
                            walk_.balance.last_footstep_target_W});
    if (plan_started_ && next_footstep_ < sc_.footstep_plan.size()) ++next_footstep_;
  }

  // The ball: touches, speeds, distance from the COM, the goal line.
  if (ball_) {
    ball = world_->ball_state(*ball_);
    BallReport& br = *r_.ball;
    const double speed = ball.v_WBl.norm();
    br.max_speed = std::max(br.max_speed, speed);
    const bool touching = ball.from_character_W.squaredNorm() > 0.0;
    if (touching && !ball_touching_ && now - last_touch_time_ > kTouchGap) {
      ++br.touches;
      if (!br.first_touch_time) br.first_touch_time = now;
    }
    if (touching) last_touch_time_ = now;
    ball_touching_ = touching;
    const bool before_goal = !r_.goal || !r_.goal->scored;
    if (br.first_touch_time && before_goal)
      br.max_distance_from_com =
          std::max(br.max_distance_from_com, (ball.p_WBl.head<2>() - state_.p_WCom.head<2>()).norm());
    if (judge_) {
      if (const auto c = judge_->update(now, ball.p_WBl)) {
        if (!r_.goal->crossing) {
          r_.goal->crossing = c->p_W;
          r_.goal->lateral_miss = c->along;
        }
        if (c->scored && !r_.goal->scored) {
          r_.goal->scored = true;
          r_.goal->time = now;
          r_.goal->crossing = c->p_W;
          r_.goal->lateral_miss = c->along;
          if (task_) task_->finish();
        }
      }
    }
    // A dribble's taps: contact and launch.
    if (task_ && task_->skill() == SoccerSkill::kDribble && !task_->kicks().empty()) {
      const KickRecord& k = task_->kicks().back();
      if (task_->kicks().size() > taps_recorded_ && k.contact_time) {
        taps_recorded_ = task_->kicks().size();
        r_.tap_launches.push_back({*k.contact_time, k.com_speed, k.strength, 0.0, 0.0});
      }
      TapReport* last = r_.tap_launches.empty() ? nullptr : &r_.tap_launches.back();
      if (last && now <= last->time + 0.1 && speed > last->ball_speed) {
        last->ball_speed = speed;
        last->launch_direction = std::atan2(ball.v_WBl.y(), ball.v_WBl.x());
      }
    }
    // The kick: contact, launch, rest.
    if (task_ && task_->skill() == SoccerSkill::kKick && !task_->kicks().empty()) {
      const KickRecord& k = task_->kicks().back();
      if (task_->kicked() && task_->kicks().size() > kicks_recorded_ && k.contact_time) {
        kicks_recorded_ = task_->kicks().size();
        ball_rest_time_.reset();
        kick_contact_time_ = *k.contact_time;
        r_.kick.emplace();
        r_.kick->time = *k.contact_time;
        r_.kick->foot_speed = k.foot_speed;
        r_.kick->strength = k.strength;
        r_.kick->com_speed = k.com_speed;
        r_.kick->leg = k.leg == Side::kLeft ? "left" : "right";
        r_.kick->strike_point = k.strike;
        r_.kick->contact_offset = k.contact_offset;
        r_.kick->toe_yaw = k.toe_yaw;
        r_.kick->toe_motion_direction = k.toe_motion_direction;
        r_.kick->commanded_distance = sc_.kick_distance;
        r_.kick->attempt = static_cast<int>(kicks_recorded_);
      }
      if (kick_contact_time_ && r_.kick) {
        if (now <= *kick_contact_time_ + 0.1) {
          if (speed > r_.kick->ball_speed) {
            r_.kick->ball_speed = speed;
            r_.kick->launch_direction = std::atan2(ball.v_WBl.y(), ball.v_WBl.x());
          }
        } else if (!ball_rest_time_ && speed < kRestSpeed) {
          ball_rest_time_ = now;
          if (k.contact_p_W) r_.kick->rest_distance = (ball.p_WBl - *k.contact_p_W).head<2>().norm();
        }
      }
    }
  }

  if (i_ % sample_every_ == 0 || i_ == 1) {
    WalkSample s{now, state_.p_WCom, state_.v_WCom, heading_of(state_.bodies[model_.root].q_WB), std::nullopt};
    if (ball_) s.p_WBall = ball.p_WBl;
    r_.samples.push_back(s);
  }
  if (trace_.is_open() && i_ % trace_every_ == 0) {
    trace_ << fmt::format("{:.4f},{:.5f},{:.5f},{:.5f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.1f},{:.1f},",
                          now, state_.p_WCom.x(), state_.p_WCom.y(), state_.p_WCom.z(), state_.v_WCom.x(),
                          state_.v_WCom.y(), state_.v_WCom.z(), heading_of(state_.bodies[model_.root].q_WB),
                          walk_.steering.heading_reference, walk_.gait.stance == Side::kLeft ? "L" : "R",
                          walk_.gait.phase, state_.bodies[model_.root].p_WB.z(), state_.foot_grf_W[0].z(),
                          state_.foot_grf_W[1].z());
    if (ball_)
      trace_ << fmt::format("{:.4f},{:.4f},{:.4f},", ball.p_WBl.x(), ball.p_WBl.y(), ball.p_WBl.z());
    else
      trace_ << ",,,";
    trace_ << (task_ ? to_string(task_->phase()) : "walk");
    for (Side side : {Side::kLeft, Side::kRight}) {
      const Eigen::Vector3d& a = state_.joints[controller_->legs().ankle_of(side)].anchor_W;
      trace_ << fmt::format(",{:.4f},{:.4f},{:.4f}", a.x(), a.y(), a.z());
    }
    if (task_)
      trace_ << fmt::format(",{:.4f},{:.4f},{}", task_->approach().along, task_->approach().cross,
                            task_->approach().on_line ? 1 : 0);
    else
      trace_ << ",,,";
    trace_ << "\n";
  }

  // A blown-up engine state is not an outcome: say so instead of reporting a fall.
  const FallCheck fall = check_fall(model_, state_);
  std::optional<std::string> blown;
  if (fall.blew_up) blown = check_blow_up(model_, state_);  // once, on the way out: the bare reason
  else if (ball_) blown = ball_blow_up(ball);
  if (blown) {
    const DataError error("simulation", fmt::format("t = {:.4f} s", now),
                          fmt::format("the physics blew up: {}; a push, gain or time step far out of range?", *blown));
    if (sc_.blow_up_is_error) throw error;
    r_.simulation_error = error.what();
    if (!r_.samples.empty() && r_.samples.back().time == now) r_.samples.pop_back();  // taken this tick: noise
    finished_ = true;
    return;
  }
  if (fall.fell && !r_.fell) {
    r_.fell = true;
    r_.fall_time = now;
    r_.fall_reason = fall.reason;
    if (sc_.stop_on_fall) finished_ = true;
  }
  // Soccer runs end once their outcome is decided (and, after a kick, the
  // biped has had time to show it keeps walking).
  if (task_ && !end_time_) {
    if (task_->skill() == SoccerSkill::kDribble && r_.goal && r_.goal->scored) end_time_ = now + 1.0;
    if (task_->skill() == SoccerSkill::kKick && kick_contact_time_) {
      const bool decided = (r_.goal && r_.goal->crossing) || (ball_rest_time_ && !task_->may_kick_again());
      if (decided) end_time_ = std::max(now, *kick_contact_time_ + sc_.linger);
    }
  }
  if (end_time_ && now >= *end_time_) finished_ = true;
  if (i_ >= n_steps_) finished_ = true;
}

ScenarioReport ScenarioRun::report() {
  finish_report();
  return r_;
}

void ScenarioRun::finish_report() {
  wall_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  r_.sim_time = world_->time();
  r_.steps = world_->steps();
  r_.wall_time = wall_;
  r_.real_time_factor = wall_ > 0 ? r_.sim_time / wall_ : 0.0;
  // After a blow-up the state is noise: end where the last 10 Hz sample was.
  const WalkSample* last_sane = r_.simulation_error && !r_.samples.empty() ? &r_.samples.back() : nullptr;
  r_.biped_end = last_sane ? last_sane->p_WCom : state_.p_WCom;
  const Eigen::Vector3d travel = r_.biped_end - r_.biped_start;
  r_.distance = travel.head<2>().norm();
  const double travel_time = last_sane ? last_sane->time : r_.sim_time;
  r_.mean_speed = travel_time > 0 ? r_.distance / travel_time : 0.0;
  r_.steps_taken = walk_.gait.steps_taken;
  r_.final_heading = last_sane ? last_sane->heading : heading_of(state_.bodies[model_.root].q_WB);
  r_.tracking_error_rms = tracking_n_ > 0 ? std::sqrt(tracking_sum_ / tracking_n_) : 0.0;
  if (ball_) {
    BallReport& br = *r_.ball;
    br.end = last_sane && last_sane->p_WBall ? *last_sane->p_WBall : world_->ball_state(*ball_).p_WBl;
    br.distance_travelled = (br.end - br.start).head<2>().norm();
    // Mean ball speed toward where it went, first touch → goal (or the end).
    if (br.first_touch_time) {
      const double t1 = r_.goal && r_.goal->time ? *r_.goal->time : r_.sim_time;
      const WalkSample* a = nullptr;
      const WalkSample* b = nullptr;
      for (const WalkSample& s : r_.samples) {
        if (!s.p_WBall) continue;
        if (!a && s.time >= *br.first_touch_time) a = &s;
        if (s.time <= t1) b = &s;
      }
      if (a && b && b->time > a->time) {
        Eigen::Vector3d end = *b->p_WBall;
        double t_end = b->time;
        if (r_.goal && r_.goal->crossing && r_.goal->time) {
          end = *r_.goal->crossing;
          t_end = *r_.goal->time;
        }
        br.mean_speed_after_first_touch = (end - *a->p_WBall).head<2>().norm() / (t_end - a->time);
      }
    }
  }
  if (task_) {
    r_.re_approaches = task_->re_approaches();
    r_.taps = task_->taps();
  }
  if (r_.kick && kick_contact_time_) {
    int after = 0;
    for (const Footstep& f : r_.footsteps)
      if (f.time > *kick_contact_time_) ++after;
    r_.kick->walking_after = !r_.fell && r_.sim_time >= *kick_contact_time_ + sc_.linger - 1e-9 && after >= 3;
  }
  switch (sc_.skill) {
    case ScenarioSkill::kWalk: r_.success = !r_.fell; break;
    case ScenarioSkill::kDribble: r_.success = !r_.fell && r_.goal && r_.goal->scored; break;
    case ScenarioSkill::kKick:
      r_.success = !r_.fell && r_.kick && r_.kick->walking_after && (!r_.goal || r_.goal->scored);
      // On an open field with a commanded distance, the ball must also stop within ±20% of it.
      if (r_.success && !r_.goal && sc_.kick_distance)
        r_.success = r_.kick->rest_distance &&
                     std::abs(*r_.kick->rest_distance - *sc_.kick_distance) <= 0.2 * *sc_.kick_distance;
      break;
  }
  if (r_.simulation_error) r_.success = false;
  if (!report_done_ && !sc_.fel_save_path.empty()) {
    std::ofstream out(sc_.fel_save_path);
    if (!out) throw DataError("--fel-save", sc_.fel_save_path, "cannot open file for writing");
    out << walk_.fel.learner.to_json() << "\n";
  }
  report_done_ = true;
}

}  // namespace soccerbiped
