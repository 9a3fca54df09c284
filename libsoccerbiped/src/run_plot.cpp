#include "soccerbiped/run_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "soccerbiped/data_error.hpp"

namespace soccerbiped {

std::string run_plot_svg(const ScenarioReport& r) {
  // World x right, world y up in the picture; 100 px per metre, 0.5 m margin.
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  auto grow = [&](const Eigen::Vector3d& p) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  };
  for (const WalkSample& s : r.samples) grow(s.p_WCom);
  for (const Footstep& f : r.footsteps) grow(f.p_W);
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
}

}  // namespace soccerbiped
