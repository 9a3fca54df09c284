#include "summary.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "families.hpp"
#include "soccerbiped_programs/statistics.hpp"

namespace soccerbiped::eval {

std::string success_cell(int successes, int trials) {
  if (trials == 0) return "–";
  return fmt::format("{}/{} ({:.0f}%)", successes, trials, 100.0 * successes / trials);
}

std::string interval_cell(int successes, int trials) {
  const ProportionInterval ci = wilson_interval(successes, trials);
  return fmt::format("{:.1f}–{:.1f}%", 100.0 * ci.lower, 100.0 * ci.upper);
}

namespace {

bool blew_up(const TrialRecord& r) {
  return r.report.is_object() && r.report.contains("simulation_error") && r.report["simulation_error"].is_string();
}

std::string median_cell(const std::vector<const TrialRecord*>& rows, const Metric& m) {
  std::vector<double> values;
  for (const TrialRecord* r : rows) {
    const auto it = r->metrics.find(m.key);
    if (it != r->metrics.end() && it->second && std::isfinite(*it->second)) values.push_back(*it->second);
  }
  if (values.empty()) return "–";
  return fmt::format("{:.{}f} (n={})", median(values), m.decimals, values.size());
}

std::string family_table(const FamilyDef& family, const std::vector<const TrialRecord*>& records) {
  std::string summary = family.summary;
  if (!summary.empty()) summary[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(summary[0])));
  std::string md = fmt::format("### {}\n\n{}.\n\n| engine | trials | success | 95% CI | falls |", family.name,
                               summary);
  for (const Metric& m : family.metrics) md += fmt::format(" median {} |", m.label);
  md += " median real-time factor |\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < family.metrics.size(); ++i) md += "---|";
  md += "---|\n";

  std::vector<std::string> engines;
  for (const TrialRecord* r : records)
    if (std::find(engines.begin(), engines.end(), r->backend) == engines.end()) engines.push_back(r->backend);
  for (const std::string& engine : engines) {
    std::vector<const TrialRecord*> rows;
    for (const TrialRecord* r : records)
      if (r->backend == engine) rows.push_back(r);
    const int n = static_cast<int>(rows.size());
    const int ok = static_cast<int>(std::count_if(rows.begin(), rows.end(), [](auto* r) { return r->success; }));
    const int falls = static_cast<int>(std::count_if(rows.begin(), rows.end(), [](auto* r) { return r->fell; }));
    std::vector<double> rtf;
    for (const TrialRecord* r : rows) rtf.push_back(r->real_time_factor());
    md += fmt::format("| {} | {} | {} | {} | {} |", engine, n, success_cell(ok, n), interval_cell(ok, n), falls);
    for (const Metric& m : family.metrics) md += " " + median_cell(rows, m) + " |";
    md += fmt::format(" {:.1f}× |\n", median(rtf));
  }
  md += "\nMedians are over the trials where the metric applies (n of them).\n";
  for (const std::string& engine : engines) {
    int blown = 0;
    for (const TrialRecord* r : records) blown += r->backend == engine && blew_up(*r) ? 1 : 0;
    if (blown > 0)
      md += fmt::format("\nOn {}, {} trial{} ended when the physics blew up (failures; see `simulation_error` in the records).\n",
                        engine, blown, blown == 1 ? "" : "s");
  }
  if (family.detail_tables) md += "\n" + family.detail_tables(records);
  return md;
}

}  // namespace

Soundness soundness(const std::vector<TrialRecord>& records) {
  std::vector<std::pair<std::string, std::string>> order;  // (family, engine) as first met
  std::map<std::pair<std::string, std::string>, Soundness> rows;
  Soundness total;
  for (const TrialRecord& r : records) {
    const auto key = std::make_pair(r.family, r.backend);
    if (!rows.count(key)) order.push_back(key);
    for (Soundness* s : {&rows[key], &total}) {
      ++s->trials;
      s->falls += r.fell ? 1 : 0;
      s->blow_ups += blew_up(r) ? 1 : 0;
      s->non_finite += r.non_finite.empty() ? 0 : 1;
    }
  }
  const auto row = [](const std::string& family, const std::string& engine, const Soundness& s) {
    return fmt::format("| {} | {} | {} | {} | {} | {} |\n", family, engine, s.trials, s.falls, s.blow_ups, s.non_finite);
  };
  total.table = "| family | engine | trials | falls | blow-ups | non-finite |\n|---|---|---|---|---|---|\n";
  for (const auto& key : order) total.table += row(key.first, key.second, rows[key]);
  total.table += row("**all**", "", total);
  return total;
}

std::string summary_tables(const std::vector<TrialRecord>& records) {
  for (const TrialRecord& r : records) find_family(r.family);  // throws for an unknown one
  std::string md;
  for (const FamilyDef& family : families()) {  // in the order families() lists them
    const std::string& name = family.name;
    std::vector<const TrialRecord*> mine;
    for (const TrialRecord& r : records)
      if (r.family == name) mine.push_back(&r);
    if (mine.empty()) continue;
    md += (md.empty() ? "" : "\n") + family_table(family, mine);
  }
  return md;
}

}  // namespace soccerbiped::eval
