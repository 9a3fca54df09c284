// The top-down SVG plot of a run: well-formed, with the COM path and footsteps.

#include <catch2/catch.hpp>

#include "soccerbiped_programs/run_plot.hpp"

using namespace soccerbiped;
using Catch::Matchers::Contains;

TEST_CASE("the run plot is an SVG with the COM path and one mark per footstep") {
  ScenarioReport r;
  r.scenario = "walk";
  r.backend = "none";
  for (int i = 0; i <= 20; ++i)
    r.samples.push_back({0.1 * i, Eigen::Vector3d(0.09 * i, 0.02 * (i % 2), 1.0), Eigen::Vector3d::Zero(), 0.0});
  r.footsteps.push_back({0.5, 0, Eigen::Vector3d(0.4, 0.1, 0.05), std::nullopt});
  r.footsteps.push_back({1.0, 1, Eigen::Vector3d(0.8, -0.1, 0.05), Eigen::Vector3d(0.82, -0.1, 0.05)});
  const std::string svg = run_plot_svg(r);
  CHECK_THAT(svg, Contains("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_THAT(svg, Contains("<polyline id=\"com-path\""));
  CHECK_THAT(svg, Contains("<g id=\"footsteps\">"));
  // 2 footsteps + 1 requested target ring.
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  CHECK(circles == 3);
  // Balanced tags: every element opened is closed.
  CHECK(svg.find("</svg>") != std::string::npos);
  std::size_t open_g = 0, close_g = 0;
  for (std::size_t at = svg.find("<g "); at != std::string::npos; at = svg.find("<g ", at + 1)) ++open_g;
  for (std::size_t at = svg.find("</g>"); at != std::string::npos; at = svg.find("</g>", at + 1)) ++close_g;
  CHECK(open_g == close_g);
  CHECK_THROWS_WITH(write_run_plot(r, "/no/such/dir/p.svg"), Contains("--svg: /no/such/dir/p.svg"));
}

TEST_CASE("the run plot of a soccer run has the ball path, the kick and the goal") {
  ScenarioReport r;
  r.scenario = "kick";
  r.backend = "none";
  for (int i = 0; i <= 30; ++i) {
    WalkSample s{0.1 * i, Eigen::Vector3d(0.09 * i, 0.0, 1.0), Eigen::Vector3d::Zero(), 0.0, std::nullopt};
    s.p_WBall = Eigen::Vector3d(i < 20 ? 3.0 : 3.0 + 0.8 * (i - 20), 0.0, 0.11);
    r.samples.push_back(s);
  }
  r.ball.emplace();
  r.ball->first_touch_time = 2.0;
  r.ball->touches = 1;
  r.kick.emplace();
  r.kick->contact_time = 2.0;
  r.kick->ball_speed = 8.0;
  GoalDef g;
  g.center_W = Eigen::Vector2d(14.0, 0.0);
  r.goal_def = g;
  r.goal_normal_W = Eigen::Vector2d(-1.0, 0.0);
  r.goal.emplace();
  const std::string svg = run_plot_svg(r);
  CHECK_THAT(svg, Contains("<polyline id=\"ball-path\""));
  CHECK_THAT(svg, Contains("<circle id=\"first-touch\""));
  CHECK_THAT(svg, Contains("<path id=\"kick\""));
  CHECK_THAT(svg, Contains("<g id=\"goal\">"));
  // The extent holds the goal (x to 14 m, posts at y = ±3.72 m) with 0.5 m
  // margins rounded out to whole metres, at 100 px per metre.
  CHECK_THAT(svg, Contains("width=\"1600\" height=\"1000\""));
}
