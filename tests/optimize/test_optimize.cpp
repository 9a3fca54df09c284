// The parts of soccerbiped-optimize without an engine: the study file and
// its errors, candidate files, objectives and their intervals, the history
// (and resuming from one cut short), the plot.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "history.hpp"
#include "history_plot.hpp"
#include "objective.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "study.hpp"
#include "validation.hpp"

using namespace soccerbiped;
using namespace soccerbiped::optimize;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const std::vector<std::string> kEngines = {"ode", "bullet"};

json valid_study() {
  return json::parse(R"({
    "schema": "soccerbiped.study/1", "name": "t", "family": "kick-distance", "engines": ["ode", "bullet"],
    "trials": 4, "seeds": [1, 2], "held_out": {"seeds": [3], "trials": 10},
    "parameters": [
      {"name": "gain", "file": "skill", "pointer": "/kick/distance_speed_gain", "lower": 0.5, "upper": 2.5},
      {"file": "skill", "pointer": "/kick/strength_by_distance/6/0", "lower": 9.0, "upper": 11.5},
      {"file": "walk", "pointer": "/gains/default/kp", "lower": 100, "upper": 500}
    ],
    "objective": {"statistic": "fraction_within", "metric": "rest_error", "bound": 0.15, "goal": "maximize",
                  "fall_penalty": 1.0},
    "budget": {"generations": 3, "population": 6}
  })");
}

Study parse(const json& j) { return parse_study(j.dump(), "s.json", kEngines); }

std::string error_of(const json& j) {
  try {
    parse(j);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

eval::TrialRecord record(const std::string& engine, std::optional<double> rest_error, bool success, bool fell = false) {
  eval::TrialRecord r;
  r.backend = engine;
  r.metrics["rest_error"] = rest_error;
  r.success = success;
  r.fell = fell;
  return r;
}

}  // namespace

TEST_CASE("a study reads its parameters' base values from the base files") {
  const Study s = parse(valid_study());
  CHECK(s.engines == kEngines);
  CHECK(s.parameters[0].name == "gain");
  CHECK(s.parameters[0].base == 1.45);
  CHECK(s.parameters[1].name == "/kick/strength_by_distance/6/0");
  CHECK(s.parameters[1].base == 10.21);
  CHECK(s.parameters[2].file == FileRole::kWalk);
  CHECK(s.parameters[2].base == 300);
  CHECK(s.objective.statistic == Statistic::kFractionWithin);
  CHECK(s.objective.maximize);
  CHECK(s.sigma0 == 0.2);
}

TEST_CASE("the search may run at a cheaper step — the held-out runs take the shipped one unless told") {
  json j = valid_study();
  j["dt"] = 0.001;
  j["solver"] = "iterative";
  j["solver_iterations"] = 20;
  const Study cheap = parse(j);
  CHECK(cheap.step.dt == 0.001);
  CHECK(cheap.step.solver == "iterative");
  CHECK(cheap.step.solver_iterations == 20);
  CHECK_FALSE(cheap.held_out_step.dt.has_value());
  CHECK(cheap.held_out_step.solver == "exact");
  CHECK(cheap.held_out_step.solver_iterations == 0);

  j["held_out"]["dt"] = 0.00025;
  j["held_out"]["solver"] = "exact";
  const Study fine = parse(j);
  CHECK(fine.held_out_step.dt == 0.00025);
  CHECK(fine.step.dt == 0.001);

  j["held_out"]["dt"] = 0.5;
  CHECK(error_of(j) == "s.json: /held_out/dt: must be in [1e-05, 0.01] s, got 0.5");
  j["held_out"]["dt"] = 0.0005;
  j["held_out"]["solver"] = "quick";
  CHECK(error_of(j) == "s.json: /held_out/solver: expected exact or iterative, got 'quick'");
}

TEST_CASE("a study's ranges replace some of its family's and are checked when it is read") {
  json j = valid_study();
  j["family"] = "walk-push";
  j["parameters"] = json::parse(R"([{"file": "walk", "pointer": "/gains/default/kp", "lower": 100, "upper": 500}])");
  j["objective"] = json::parse(R"({"statistic": "success_rate", "goal": "maximize"})");
  CHECK(parse(j).ranges.section("walk-push").range("force", 0, 1e4).lower == 100.0);  // the built-in ranges
  j["ranges"] = {{"force", {300.0, 600.0}}};
  const Study s = parse(j);
  CHECK(s.ranges.section("walk-push").range("force", 0, 1e4).lower == 300.0);
  CHECK(s.ranges.section("walk-push").range("direction_deg", -360, 360).lower == -180.0);  // the rest kept
  CHECK_THAT(s.ranges.text(), Contains("300"));

  j["ranges"] = {{"force", {600.0, 300.0}}};
  CHECK_THAT(error_of(j), Contains("s.json: /ranges: /walk-push/force"));
  j["ranges"] = {{"forse", {300.0, 600.0}}};
  CHECK_THAT(error_of(j), Contains("/walk-push/forse"));
  j["ranges"] = 3;
  CHECK(error_of(j) == "s.json: /ranges: expected an object of walk-push ranges");
}

TEST_CASE("a bad study is refused with the file, the JSON path and the reason") {
  json j = valid_study();
  j["parameters"].erase(2);
  auto with = [&](const std::function<void(json&)>& change) {
    json k = j;
    change(k);
    return error_of(k);
  };
  CHECK(error_of(j) == "no error");
  CHECK(with([](json& k) { k["parameters"][0]["pointer"] = "/kick/no_such_gain"; }) ==
        "s.json: /parameters/0/pointer: /kick/no_such_gain does not exist in the skill file");
  CHECK(with([](json& k) { k["parameters"][0]["pointer"] = "/kick/leg"; }) ==
        "s.json: /parameters/0/pointer: /kick/leg in the skill file is not a number");
  CHECK(with([](json& k) { k["parameters"][0]["pointer"] = "kick"; }) ==
        "s.json: /parameters/0/pointer: 'kick' is not a JSON pointer (RFC 6901, e.g. /kick/reference_speed)");
  CHECK(with([](json& k) { k["parameters"][1]["lower"] = 12.0; }) ==
        "s.json: /parameters/1: bounds reversed or empty: lower 12 >= upper 11.5");
  CHECK(with([](json& k) { k["budget"]["generations"] = 0; }) ==
        "s.json: /budget/generations: expected a whole number in [1, 100000], got 0");
  CHECK(with([](json& k) { k["budget"]["population"] = 4; }) ==
        "s.json: /budget/population: expected a whole number in [5, 10000], got 4");
  CHECK(with([](json& k) { k.erase("budget"); }) == "s.json: /budget: missing");
  CHECK(with([](json& k) { k["parameters"] = json::array(); }) == "s.json: /parameters: expected a non-empty array");
  CHECK(with([](json& k) { k["family"] = "kick-distanse"; }) == "s.json: /family: unknown family 'kick-distanse'");
  CHECK_THAT(with([](json& k) { k["engines"][1] = "physx"; }), Contains("/engines/1: unknown engine"));
  CHECK(with([](json& k) { k["engines"][1] = "ode"; }) == "s.json: /engines/1: 'ode' is listed twice");
  CHECK_THAT(with([](json& k) { k["objective"]["metric"] = "rest_eror"; }),
             Contains("/objective/metric: 'rest_eror' is not a metric of the kick-distance family (known: "));
  CHECK(with([](json& k) { k["held_out"]["seeds"] = {2}; }) ==
        "s.json: /held_out/seeds/0: seed 2 is also optimised on: held-out seeds must be others");
  CHECK_THAT(with([](json& k) { k["budget"]["gens"] = 3; }), Contains("/budget/gens: unknown field"));
  CHECK(with([](json& k) { k["reevaluate"] = {{"top", 7}, {"seeds", {9}}}; }) ==
        "s.json: /reevaluate/top: expected a whole number in [1, 6], got 7");
  CHECK(with([](json& k) { k["reevaluate"] = {{"top", 2}, {"seeds", {9, 3}}}; }) ==
        "s.json: /reevaluate/seeds/1: seed 3 is also searched on or held out: re-evaluation seeds must be others");
  CHECK(with([](json& k) { k["reevaluate"] = {{"top", 2}, {"seeds", {9}}}; }) == "no error");
  CHECK(with([](json& k) { k["objective"]["missing"] = "ignore"; }) ==
        "s.json: /objective/missing: expected skip or worst, got 'ignore'");
  CHECK(with([](json& k) {
          k["objective"] = {{"statistic", "success_rate"}, {"goal", "maximize"}, {"missing", "worst"}};
        }) == "s.json: /objective/missing: success_rate takes no metric, so nothing can be missing");
  CHECK(parse([&] { json k = j; k["objective"]["missing"] = "worst"; return k; }()).objective.missing_is_worst);
  CHECK(with([](json& k) { k["family"] = "walk-push"; }) == "s.json: /parameters/0/file: the walk-push family runs no skill");
  CHECK(with([](json& k) { k["trials"] = 2.5; }) == "s.json: /trials: expected a whole number in [1, 100000], got 2.5");
  CHECK(with([](json& k) { k["cmaes"] = {{"sigma0", 0.0}}; }) == "s.json: /cmaes/sigma0: must be in (0, 1], got 0");
  CHECK(error_of(json::parse("[1]")) == "s.json: expected an object");
  CHECK_THROWS_AS(parse_study("{\"schema\": ", "s.json", kEngines), DataError);
}

TEST_CASE("a second validation may take other held-out seeds, never one the search saw") {
  json j = valid_study();
  j["reevaluate"] = {{"top", 2}, {"seeds", {9}}};
  Study s = parse(j);
  use_held_out_seeds(&s, {11, 12}, "--seeds");
  CHECK(s.held_out_seeds == std::vector<std::uint64_t>{11, 12});
  CHECK_THROWS_WITH(use_held_out_seeds(&s, {11, 2}, "--seeds"),
                    "--seeds: seed 2 is searched or re-evaluated on by s.json: held-out seeds must be others");
  CHECK_THROWS_WITH(use_held_out_seeds(&s, {9}, "--seeds"),
                    "--seeds: seed 9 is searched or re-evaluated on by s.json: held-out seeds must be others");
  CHECK_THROWS_WITH(use_held_out_seeds(&s, {13, 13}, "--seeds"), "--seeds: seed 13 is listed twice");
  CHECK(s.held_out_seeds == std::vector<std::uint64_t>{11, 12});  // a refused list changes nothing
}

TEST_CASE("a candidate's files carry its values and keep everything else") {
  const Study s = parse(valid_study());
  const CandidateFiles files = candidate_files(s, {2.0, 10.5, 250.0});
  const json skill = json::parse(files.skill_json);
  CHECK(skill["kick"]["distance_speed_gain"] == 2.0);
  CHECK(skill["kick"]["strength_by_distance"][6][0] == 10.5);
  json expected = json::parse(s.skill_text);
  expected["kick"]["distance_speed_gain"] = 2.0;
  expected["kick"]["strength_by_distance"][6][0] = 10.5;
  CHECK(skill == expected);
  json walk = json::parse(s.walk_text);
  walk["gains"]["default"]["kp"] = 250.0;
  CHECK(json::parse(files.walk_json) == walk);
}

TEST_CASE("objectives: statistics per engine, falls, engines combined") {
  Objective o;
  o.statistic = Statistic::kFractionWithin;
  o.metric = "rest_error";
  o.bound = 0.15;
  o.maximize = true;
  o.fall_penalty = 1.0;
  const std::vector<eval::TrialRecord> records = {
      record("ode", 0.1, true), record("ode", -0.14, true), record("ode", 0.3, false), record("ode", std::nullopt, false, true),
      record("bullet", 0.01, true), record("bullet", 0.5, false)};
  const Score s = score_records(o, kEngines, records);
  CHECK(s.engines.at("ode").statistic == Approx(0.5));  // the missing metric counts as outside
  CHECK(s.engines.at("ode").fall_rate == Approx(0.25));
  CHECK(s.engines.at("bullet").statistic == Approx(0.5));
  CHECK(s.objective == Approx(-0.5 + 0.25 - 0.5));
  o.worst_engine = true;
  CHECK(score_records(o, kEngines, records).objective == Approx(-0.25));

  o.statistic = Statistic::kMedian;
  o.absolute = true;
  o.maximize = false;
  o.fall_penalty = 0;
  std::vector<const eval::TrialRecord*> ode;
  for (const auto& r : records)
    if (r.backend == "ode") ode.push_back(&r);
  CHECK(statistic_of(o, ode) == Approx(0.14));  // median of 0.1, 0.14, 0.3
  o.statistic = Statistic::kQuantile;
  o.quantile = 1.0;
  CHECK(statistic_of(o, ode) == Approx(0.3));
  o.statistic = Statistic::kMin;
  CHECK(statistic_of(o, ode) == Approx(0.1));
  CHECK_THROWS_WITH(score_records(o, {"mujoco"}, records), "no trial records of engine mujoco");
}

TEST_CASE("a trial without the metric can count as the worst value instead of being left out") {
  Objective o;
  o.statistic = Statistic::kMedian;
  o.metric = "rest_error";
  o.maximize = false;
  // Two of five never have the metric (a kick that never scored has no goal time).
  const std::vector<eval::TrialRecord> records = {record("ode", 5.0, true), record("ode", 6.0, true),
                                                  record("ode", 7.0, true), record("ode", std::nullopt, false),
                                                  record("ode", std::nullopt, false)};
  std::vector<const eval::TrialRecord*> ode;
  for (const auto& r : records) ode.push_back(&r);
  CHECK(statistic_of(o, ode) == Approx(6.0));  // left out: the median of the three that scored
  o.missing_is_worst = true;
  CHECK(statistic_of(o, ode) == Approx(7.0));  // 5, 6, 7, inf, inf
  CHECK(metric_values(o, ode).back() == std::numeric_limits<double>::infinity());
  o.maximize = true;
  CHECK(statistic_of(o, ode) == Approx(5.0));  // -inf, -inf, 5, 6, 7
  o.maximize = false;
  std::vector<eval::TrialRecord> most_missing(records.begin(), records.begin() + 2);
  for (int i = 0; i < 3; ++i) most_missing.push_back(record("ode", std::nullopt, false));
  most_missing.push_back(record("bullet", 1.0, true));
  // A median that is itself missing scores as badly as any statistic can, a finite number for CMA-ES.
  const Score s = score_records(o, {"ode", "bullet"}, most_missing);
  CHECK(s.objective == Approx(1e6 + 1.0));
  CHECK(objective_label(o) == "median rest_error (none: worst)");
}

TEST_CASE("validation intervals: Wilson for rates, order statistics for a median") {
  Objective o;
  o.statistic = Statistic::kSuccessRate;
  std::vector<eval::TrialRecord> all;
  for (int i = 0; i < 100; ++i) all.push_back(record("ode", i / 100.0, i < 90));
  std::vector<const eval::TrialRecord*> ptrs;
  for (const auto& r : all) ptrs.push_back(&r);
  Estimate e = estimate(o, ptrs);
  CHECK(e.value == Approx(0.9));
  CHECK(*e.lower == Approx(0.8256).margin(1e-3));  // Wilson 90/100
  CHECK(*e.upper == Approx(0.9448).margin(1e-3));
  o.statistic = Statistic::kMedian;
  o.metric = "rest_error";
  e = estimate(o, ptrs);
  CHECK(e.value == Approx(0.495));
  // n = 100: ranks 40 and 60 (1-based) of 0.00 … 0.99.
  CHECK(*e.lower == Approx(0.39));
  CHECK(*e.upper == Approx(0.59));
  ptrs.resize(3);  // too few for a 95% interval of a median
  CHECK_FALSE(estimate(o, ptrs).lower.has_value());
}

TEST_CASE("a history keeps every finished evaluation and resumes after a cut") {
  json j = valid_study();
  j["parameters"].erase(2);
  const Study s = parse(j);
  const std::string path = (std::filesystem::temp_directory_path() / "soccerbiped_history_test.jsonl").string();
  {
    HistoryFile h(path, s, false);
    for (int k = 0; k < 3; ++k) {
      Evaluation e;
      e.index = k;
      e.generation = k / 2;
      e.candidate = k % 2;
      e.x = {1.0 + k / 3.0, 10.0};
      e.score.objective = -0.1 * k;
      e.score.engines["ode"] = {0.1 * k, 0.0, 1.0, 4};
      h.append(e);
    }
  }
  { std::ofstream(path, std::ios::app) << "{\"candidate\":1,\"eng"; }  // a line cut short
  HistoryFile resumed(path, s, true);
  REQUIRE(resumed.resumed().size() == 3);
  CHECK(resumed.resumed()[1].x[0] == 1.0 + 1 / 3.0);  // exactly: doubles round-trip through the JSON
  CHECK(resumed.resumed()[2].score.objective == -0.2 * 1.0 + 0.0);
  CHECK(resumed.resumed()[2].score.engines.at("ode").trials == 4);
  CHECK(read_history(path, s).size() == 3);  // the cut line is gone from the file too

  json other = j;
  other["trials"] = 5;
  CHECK_THROWS_WITH(HistoryFile(path, parse(other), true), Contains("a history of another study"));
  std::remove(path.c_str());
}

TEST_CASE("the history plot shows every candidate, the best so far and the base") {
  json j = valid_study();
  j["parameters"].erase(2);
  const Study s = parse(j);
  std::vector<Evaluation> h;
  for (int k = 0; k < 12; ++k) {
    Evaluation e;
    e.index = k;
    e.generation = k / 6;
    e.candidate = k % 6;
    e.x = {1.0, 10.0};
    e.score.objective = -0.5 - 0.01 * k;
    h.push_back(e);
  }
  h[3].error = "refused";
  const std::string svg = history_svg(s, h);
  std::size_t dots = 0;
  for (std::size_t at = 0; (at = svg.find("<circle", at)) != std::string::npos; ++at) ++dots;
  CHECK(dots == 11);  // the refused candidate is not drawn
  CHECK_THAT(svg, Contains(">base</text>"));
  CHECK_THAT(svg, Contains("<polyline"));
}
