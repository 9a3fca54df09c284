#include "soccerbiped_programs/run_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

std::string run_plot_svg(const ScenarioReport& r) {
  // World x right, world y up in the picture; 100 px per metre, 0.5 m margin.
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  auto grow = [&](const Eigen::Vector3d& p) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  };
  for (const WalkSample& s : r.samples) {
    grow(s.p_WCom);
    if (s.p_WBall) grow(*s.p_WBall);
  }
  for (const Footstep& f : r.footsteps) grow(f.p_W);
  // The goal mouth: its centre and both posts [m], W.
  std::optional<std::array<Eigen::Vector3d, 2>> posts;
  if (r.goal_def && r.goal_normal_W) {
    const Eigen::Vector2d& n = *r.goal_normal_W;
    const Eigen::Vector2d line(n.y(), -n.x());
    const double half = 0.5 * r.goal_def->width + r.goal_def->post_half;
    const Eigen::Vector2d a = r.goal_def->center_W - half * line, b = r.goal_def->center_W + half * line;
    posts = std::array<Eigen::Vector3d, 2>{Eigen::Vector3d(a.x(), a.y(), 0), Eigen::Vector3d(b.x(), b.y(), 0)};
    grow((*posts)[0]);
    grow((*posts)[1]);
  }
  x0 = std::floor(x0 - 0.5); x1 = std::ceil(x1 + 0.5);
  y0 = std::floor(y0 - 0.5); y1 = std::ceil(y1 + 0.5);
  const double k = 100.0;
  auto px = [&](double x) { return (x - x0) * k; };
  auto py = [&](double y) { return (y1 - y) * k; };

  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">\n"
      "<title>{} on {}: {:.1f} s, {}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#f4f8f0\"/>\n<g id=\"grid\" stroke=\"#d0dccb\" stroke-width=\"1\">\n",
      (x1 - x0) * k, (y1 - y0) * k, (x1 - x0) * k, (y1 - y0) * k, r.scenario, r.backend, r.sim_time,
      r.success ? "success" : "failure");
  for (double x = x0; x <= x1 + 1e-9; x += 1.0)
    out += fmt::format("<line x1=\"{:.1f}\" y1=\"0\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", px(x), px(x), (y1 - y0) * k);
  for (double y = y0; y <= y1 + 1e-9; y += 1.0)
    out += fmt::format("<line x1=\"0\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", py(y), (x1 - x0) * k, py(y));
  out += "</g>\n<polyline id=\"com-path\" fill=\"none\" stroke=\"#222\" stroke-width=\"2\" points=\"";
  for (const WalkSample& s : r.samples) out += fmt::format("{:.1f},{:.1f} ", px(s.p_WCom.x()), py(s.p_WCom.y()));
  out += "\"/>\n<g id=\"footsteps\">\n";
  for (const Footstep& f : r.footsteps) {
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>\n", px(f.p_W.x()), py(f.p_W.y()),
                       f.side == 0 ? "#2060d0" : "#d03030");
    if (f.target_W)
      out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"6\" fill=\"none\" stroke=\"#888\"/>\n",
                         px(f.target_W->x()), py(f.target_W->y()));
  }
  out += "</g>\n";
  // The ball: its path, where it was first touched and where it was kicked.
  std::string ball_points;
  for (const WalkSample& s : r.samples)
    if (s.p_WBall) ball_points += fmt::format("{:.1f},{:.1f} ", px(s.p_WBall->x()), py(s.p_WBall->y()));
  if (!ball_points.empty())
    out += "<polyline id=\"ball-path\" fill=\"none\" stroke=\"#e08000\" stroke-width=\"2\" stroke-dasharray=\"6,3\" points=\"" +
           ball_points + "\"/>\n";
  auto ball_at = [&](double t) -> std::optional<Eigen::Vector3d> {
    const WalkSample* best = nullptr;
    for (const WalkSample& s : r.samples)
      if (s.p_WBall && (!best || std::abs(s.time - t) < std::abs(best->time - t))) best = &s;
    if (best) return *best->p_WBall;
    return std::nullopt;
  };
  if (r.ball && r.ball->first_touch_time)
    if (const auto p = ball_at(*r.ball->first_touch_time))
      out += fmt::format("<circle id=\"first-touch\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"7\" fill=\"none\" stroke=\"#e08000\" "
                         "stroke-width=\"2\"><title>first touch at {:.2f} s ({} touches)</title></circle>\n",
                         px(p->x()), py(p->y()), *r.ball->first_touch_time, r.ball->touches);
  if (r.kick)
    if (const auto p = ball_at(r.kick->contact_time.value_or(0.0)))
      out += fmt::format("<path id=\"kick\" d=\"M {0:.1f} {1:.1f} L {2:.1f} {3:.1f} M {0:.1f} {3:.1f} L {2:.1f} {1:.1f}\" "
                         "stroke=\"#c00000\" stroke-width=\"3\"><title>kick at {4:.2f} s, {5:.1f} m/s</title></path>\n",
                         px(p->x()) - 7, py(p->y()) - 7, px(p->x()) + 7, py(p->y()) + 7, r.kick->contact_time.value_or(0.0), r.kick->ball_speed);
  if (posts)
    out += fmt::format("<g id=\"goal\"><line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#0f4d1f\" "
                       "stroke-width=\"6\"/><title>goal{}</title></g>\n",
                       px((*posts)[0].x()), py((*posts)[0].y()), px((*posts)[1].x()), py((*posts)[1].y()),
                       r.goal && r.goal->scored ? fmt::format(": scored at {:.2f} s", *r.goal->time) : "");
  if (r.fell && !r.samples.empty())
    out += fmt::format("<text id=\"fall\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"14\" fill=\"#b00\">fell at {:.2f} s</text>\n",
                       px(r.samples.back().p_WCom.x()), py(r.samples.back().p_WCom.y()) - 10, *r.fall_time);
  out += "</svg>\n";
  return out;
}

void write_run_plot(const ScenarioReport& report, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw DataError("--svg", path, "cannot open file for writing");
  out << run_plot_svg(report);
  out.flush();
  if (!out) throw DataError("--svg", path, "could not write the plot (disk full?)");
}

}  // namespace soccerbiped
