// The top-down SVG plot of a run: well-formed, with the COM path and footsteps.

#include <catch2/catch.hpp>

#include "soccerbiped/run_plot.hpp"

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
