#include "history_plot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "text_file.hpp"

namespace soccerbiped::optimize {
namespace {

constexpr double kWidth = 640, kHeight = 400, kLeft = 70, kRight = 20, kTop = 40, kBottom = 50;

// The score as the study means it: the objective with a maximised statistic's sign turned back.
double score(const Study& s, const Evaluation& e) { return s.objective.maximize ? -e.score.objective : e.score.objective; }

}  // namespace

std::string history_svg(const Study& study, const std::vector<Evaluation>& evaluations) {
  std::vector<const Evaluation*> feasible;
  for (const Evaluation& e : evaluations)
    if (e.error.empty() && e.reevaluates < 0) feasible.push_back(&e);  // re-evaluations score other seeds
  double lo = 0.0, hi = 1.0;
  int last_generation = 1;
  if (!feasible.empty()) {
    lo = hi = score(study, *feasible.front());
    for (const Evaluation* e : feasible) {
      lo = std::min(lo, score(study, *e));
      hi = std::max(hi, score(study, *e));
      last_generation = std::max(last_generation, e->generation);
    }
  }
  if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const auto px = [&](double g) { return kLeft + g / last_generation * (kWidth - kLeft - kRight); };
  const auto py = [&](double v) { return kTop + (hi - v) / (hi - lo) * (kHeight - kTop - kBottom); };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
      "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"22\" font-size=\"14\">{}: {}{}, {}</text>\n",
      kWidth, kHeight, kLeft, study.name, objective_label(study.objective),
      study.engines.size() > 1 ? (study.objective.worst_engine ? " (worst engine)" : " (summed over engines)") : "",
      study.objective.maximize ? "maximised" : "minimised");
  // Axes with five ticks each.
  svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"black\"/>\n", kLeft, kTop, kHeight - kBottom);
  svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"black\"/>\n", kLeft, kHeight - kBottom,
                     kWidth - kRight);
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + k * (hi - lo) / 4;
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:.3g}</text>\n", kLeft - 6, py(v) + 4, v);
  }
  const int tick = std::max(1, (last_generation + 4) / 5);  // whole generations, at most six ticks
  for (int g = 0; g <= last_generation; g += tick)
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", px(g), kHeight - kBottom + 18, g);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">generation</text>\n", (kLeft + kWidth - kRight) / 2,
                     kHeight - 12);
  if (!feasible.empty()) {
    const double base = score(study, evaluations.front());
    if (evaluations.front().error.empty())
      svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#d62728\" stroke-dasharray=\"6 4\"/>"
                         "<text x=\"{}\" y=\"{:.1f}\" fill=\"#d62728\" text-anchor=\"end\">base</text>\n",
                         kLeft, py(base), kWidth - kRight, py(base), kWidth - kRight, py(base) - 4);
    for (const Evaluation* e : feasible)
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"#1f77b4\" fill-opacity=\"0.5\"/>\n",
                         px(e->generation), py(score(study, *e)));
    // Best so far, at the end of each generation.
    std::string points;
    double best = study.objective.maximize ? -INFINITY : INFINITY;
    for (std::size_t i = 0; i < feasible.size(); ++i) {
      const double v = score(study, *feasible[i]);
      best = study.objective.maximize ? std::max(best, v) : std::min(best, v);
      if (i + 1 == feasible.size() || feasible[i + 1]->generation != feasible[i]->generation)
        points += fmt::format("{:.1f},{:.1f} ", px(feasible[i]->generation), py(best));
    }
    svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"/>\n", points);
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#2ca02c\">best so far</text>"
                     "<text x=\"{}\" y=\"{}\" fill=\"#1f77b4\">candidates</text>\n",
                     kLeft + 10, kTop + 14, kLeft + 110, kTop + 14);
  return svg + "</svg>\n";
}

void write_history_svg(const Study& study, const std::vector<Evaluation>& evaluations, const std::filesystem::path& path) {
  write_text_file(path, history_svg(study, evaluations), "--out");
}

}  // namespace soccerbiped::optimize
