// The parts of soccerbiped-eval: per-trial generators, the ranges file, trial
// records, the batch runner (with a stand-in family, no engine), the tables,
// and one real push-bisect trial.

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include <unistd.h>

#include <catch2/catch.hpp>

#include "batch.hpp"
#include "families.hpp"
#include "ranges.hpp"
#include "run_overrides.hpp"
#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped_builtin_backends.hpp"
#include "soccerbiped_programs/statistics.hpp"
#include "summary.hpp"
#include "trial_record.hpp"
#include "trial_seed.hpp"

using namespace soccerbiped;
using namespace soccerbiped::eval;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::StartsWith;

TEST_CASE("splitmix64 gives the reference sequence") {
  // The published splitmix64's first outputs from state 0.
  TrialRng rng(0);
  CHECK(rng.next() == 0xe220a8397b1dcdafULL);
  CHECK(rng.next() == 0x6e789e6aa1b965f4ULL);
}

TEST_CASE("a trial's generator depends on base seed, family and index only") {
  const auto first = [](std::uint64_t seed, const char* family, std::uint64_t i) {
    return trial_rng(seed, family, i).next();
  };
  CHECK(first(7, "walk-push", 3) == first(7, "walk-push", 3));
  std::set<std::uint64_t> distinct;
  for (std::uint64_t i = 0; i < 100; ++i) distinct.insert(first(7, "walk-push", i));
  CHECK(distinct.size() == 100);
  CHECK(first(7, "walk-push", 3) != first(8, "walk-push", 3));
  CHECK(first(7, "walk-push", 3) != first(7, "push-bisect", 3));

  TrialRng rng(42);
  for (int i = 0; i < 1000; ++i) {
    const double u = rng.uniform(-2.0, 5.0);
    CHECK(u >= -2.0);
    CHECK(u < 5.0);
  }
  CHECK(rng.uniform(0.2, 0.2) == 0.2);
}

TEST_CASE("shard specs") {
  const Shard s = parse_shard("1/3");
  CHECK(s.index == 1);
  CHECK(s.count == 3);
  CHECK_THROWS_WITH(parse_shard("3/3"), Equals("--shard: 3/3: need 0 <= i < n, got i = 3, n = 3"));
  CHECK_THROWS_WITH(parse_shard("1/0"), Contains("need 0 <= i < n"));
  for (const char* bad : {"1", "a/b", "-1/2", "1/2/3", "/2", ""})
    CHECK_THROWS_WITH(parse_shard(bad), Contains("expected i/n with whole numbers"));
}

namespace {

RangesFile ranges_with(const std::string& walk_push_section) {
  return RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "walk-push": )" + walk_push_section + "}",
                           "r.json");
}

void configure_walk_push(const RangesFile& file, RunSettings settings = {}) {
  find_family("walk-push").configure(file.section("walk-push"), settings);
}

const char* kGoodWalkPush =
    R"({"duration": 6, "push_start": [2, 2.9], "push_duration": [0.2, 0.2], "force": [100, 500], "direction_deg": [-180, 180]})";

}  // namespace

TEST_CASE("the built-in ranges configure every family") {
  const RangesFile builtin = RangesFile::builtin();
  std::vector<std::string> names;
  for (const FamilyDef& f : families()) names.push_back(f.name);
  builtin.allow_only_families(names);
  for (const FamilyDef& f : families()) CHECK(f.configure(builtin.section(f.name), {}));
}

TEST_CASE("ranges errors name the file, the JSON path and the reason") {
  configure_walk_push(ranges_with(kGoodWalkPush));
  CHECK_THROWS_WITH(
      configure_walk_push(ranges_with(
          R"({"duration": 6, "push_start": [2, 2.9], "push_duration": [0.2, 0.2], "force": [500, 100], "direction_deg": [-180, 180]})")),
      Equals("r.json: /walk-push/force: lower 500 > upper 100"));
  CHECK_THROWS_WITH(
      configure_walk_push(ranges_with(
          R"({"duration": 6, "push_start": [2, 2.9], "push_duration": [0.2, 0.2], "force": [100, "a"], "direction_deg": [-180, 180]})")),
      Equals("r.json: /walk-push/force/1: expected a number, got string"));
  CHECK_THROWS_WITH(configure_walk_push(ranges_with(R"({"duration": 6})")),
                    Equals("r.json: /walk-push/push_start: missing"));
  CHECK_THROWS_WITH(configure_walk_push(ranges_with(R"({"durration": 6})")),
                    StartsWith("r.json: /walk-push/durration: unknown key (expected one of: duration, "));
  CHECK_THROWS_WITH(
      configure_walk_push(ranges_with(
          R"({"duration": 2, "push_start": [2, 2.9], "push_duration": [0.2, 0.2], "force": [100, 500], "direction_deg": [-180, 180]})")),
      Equals("r.json: /walk-push/duration: 2 s ends before the latest push does (3.1 s)"));
  RunSettings short_run;
  short_run.duration = 3.0;
  CHECK_THROWS_WITH(configure_walk_push(ranges_with(kGoodWalkPush), short_run),
                    Equals("--duration: 3 s ends before the latest push does (3.1 s)"));
  CHECK_THROWS_WITH(ranges_with(R"({"duration": 6,})"), StartsWith("r.json: malformed JSON at byte"));
  CHECK_THROWS_WITH(RangesFile::parse(R"({"walk-push": {}})", "r.json"),
                    Equals("r.json: /schema: expected \"soccerbiped.eval-ranges/1\""));
  CHECK_THROWS_WITH(ranges_with(kGoodWalkPush).section("dribble"),
                    Equals("r.json: /dribble: missing (no ranges for this family)"));
  CHECK_THROWS_WITH(ranges_with(kGoodWalkPush).allow_only_families({"push-bisect"}),
                    Equals("r.json: /walk-push: unknown family (known: push-bisect)"));
  CHECK_THROWS_WITH(RangesFile::load("/no/such/ranges.json"),
                    Equals("/no/such/ranges.json: cannot open file for reading"));
  CHECK_THROWS_WITH(find_family("penalty"),
                    Equals("--family: unknown family 'penalty' (known: walk-push, push-bisect, walk-speed, footsteps, footsteps-width, "
                           "footsteps-turn, footsteps-fresh, footsteps-manoeuvre, footsteps-manoeuvre-hard, footsteps-aside, kick, "
                           "kick-long, kick-aim, "
                           "kick-distance, "
                           "dribble, moving-ball)"));
}

namespace {

// A stand-in family: no engine, parameters from the trial's generator, and
// a trial that takes longer the lower its index so they finish out of order.
FamilyDef fake_family() {
  FamilyDef f;
  f.name = "fake";
  f.summary = "a stand-in";
  f.metrics = {{"x", "x [1]", 3}};
  f.configure = [](const RangesSection&, const RunSettings&) -> TrialFn {
    return [](const TrialInput& in) {
      if (in.backend == "broken" && in.index == 2) throw DataError("fake", "/x", "trial 2 is broken");
      if (in.backend == "dying" && in.index == 1) ::_exit(3);
      ::usleep(static_cast<useconds_t>(2000 * (in.trials - in.index)));
      TrialResult r;
      const double x = in.rng->uniform(0.0, 1.0);
      r.params = {{"x", x}, {"backend_seen", in.backend}};
      r.metrics["x"] = x;
      r.metrics["none"] = std::nullopt;
      r.success = x < 0.5;
      r.sim_time = 1.0;
      r.wall_time = 0.01;
      r.report_json = R"({"schema": "soccerbiped.report/1"})";
      return r;
    };
  };
  return f;
}

std::vector<std::string> lines_of(const BatchPlan& plan) {
  std::vector<std::string> lines;
  run_batch(plan, builtin_backends(), [&](const TrialRecord& r) { lines.push_back(to_json_line(r)); });
  return lines;
}

// Two trials of a real family on the first built engine, two at a time.
std::vector<TrialRecord> two_trials(const std::string& family_name, const RangesFile& ranges) {
  const FamilyDef& family = find_family(family_name);
  BatchPlan plan;
  plan.family = &family;
  plan.trial = family.configure(ranges.section(family_name), {});
  plan.backends = {builtin_backends().names().front()};
  plan.trials = 2;
  plan.jobs = 2;
  return run_batch(plan, builtin_backends());
}

}  // namespace

TEST_CASE("a batch gives the same records in trial order whatever the jobs and shards") {
  static const FamilyDef family = fake_family();
  BatchPlan plan;
  plan.family = &family;
  plan.trial = family.configure(RangesFile::builtin().section("walk-push"), {});
  plan.backends = {"one", "two"};
  plan.trials = 7;
  plan.base_seed = 11;
  plan.jobs = 1;
  const std::vector<std::string> serial = lines_of(plan);
  REQUIRE(serial.size() == 14);
  plan.jobs = 3;
  CHECK(lines_of(plan) == serial);

  std::vector<TrialRecord> sharded;
  for (int i = 0; i < 3; ++i) {
    plan.shard = {i, 3};
    for (TrialRecord& r : run_batch(plan, builtin_backends())) sharded.push_back(std::move(r));
  }
  sort_records(&sharded, {"one", "two"});
  std::vector<std::string> merged;
  for (const TrialRecord& r : sharded) merged.push_back(to_json_line(r));
  CHECK(merged == serial);
}

TEST_CASE("a failing trial stops the batch with its error") {
  static const FamilyDef family = fake_family();
  BatchPlan plan;
  plan.family = &family;
  plan.trial = family.configure(RangesFile::builtin().section("walk-push"), {});
  plan.trials = 4;
  for (const int jobs : {1, 2}) {
    plan.jobs = jobs;
    plan.backends = {"broken"};
    CHECK_THROWS_WITH(run_batch(plan, builtin_backends()), Equals("fake: /x: trial 2 is broken"));
  }
  plan.backends = {"dying"};
  plan.jobs = 2;
  CHECK_THROWS_WITH(run_batch(plan, builtin_backends()),
                    Equals("fake trial 1 on dying: its worker died (exit status 3)"));
}

TEST_CASE("records survive a round trip through their JSON line") {
  TrialRecord r;
  r.family = "walk-push";
  r.backend = "ode";
  r.trial = 2;
  r.trials = 5;
  r.base_seed = 0xfedcba9876543210ULL;
  r.seed = 4000000000u;
  r.params = {{"force", 123.456789}};
  r.metrics = {{"a", 0.1}, {"b", std::nullopt}};
  r.success = true;
  r.sim_time = 13.0;
  r.wall_time = 1.3;
  r.report = {{"schema", "soccerbiped.report/1"}};
  r.replay = "soccerbiped-walk --duration 13";
  const std::string line = to_json_line(r);
  CHECK(to_json_line(record_from_json_line(line, "x.jsonl:1")) == line);
  CHECK_THROWS_WITH(record_from_json_line("{\"schema\": 3}", "x.jsonl:4"),
                    Equals("x.jsonl:4: /schema: not a trial record (expected schema \"soccerbiped.eval-trial/1\")"));
  CHECK_THROWS_WITH(record_from_json_line("{", "x.jsonl:5"), StartsWith("x.jsonl:5: malformed JSON at byte"));
}

TEST_CASE("the summary table counts, bounds and takes medians") {
  std::vector<TrialRecord> records;
  const double forces[] = {150, 250, 260, 420};
  for (int i = 0; i < 4; ++i) {
    TrialRecord r;
    r.family = "walk-push";
    r.backend = "ode";
    r.trial = i;
    r.trials = 4;
    r.success = i != 3;
    r.fell = i == 3;
    r.params = {{"force", forces[i]}};
    r.metrics = {{"mean_speed", r.fell ? std::nullopt : std::optional<double>(0.8 + 0.05 * i)},
                 {"fall_after_push", r.fell ? std::optional<double>(1.25) : std::nullopt}};
    r.sim_time = 10.0;
    r.wall_time = 1.0 + i;  // real-time factors 10, 5, 3.33, 2.5: median 4.17
    records.push_back(r);
  }
  const std::string md = summary_tables(records);
  INFO(md);
  // 3/4: Wilson 95% [30.06%, 95.44%].
  CHECK_THAT(md, Contains("| ode | 4 | 3/4 (75%) | 30.1–95.4% | 1 | 0.850 (n=3) | – | 1.25 (n=1) | 4.2× |"));
  CHECK_THAT(md, Contains("| ode | 200–300 | 2 | 2/2 (100%) | 34.2–100.0% |"));
  CHECK_THAT(md, Contains("| ode | 400–500 | 1 | 0/1 (0%) | 0.0–79.3% |"));
}

TEST_CASE("push-bisect brackets the largest survived push", "[engine]") {
  // A short walk and a coarse tolerance keep this to a few seconds.
  const RangesFile file = RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "push-bisect": {
      "duration": 3.5, "push_starts": [2.5], "push_duration": 0.2, "force_bracket": [0, 1600],
      "tolerance": 200, "first_direction_deg": 180}})",
                                            "r.json");
  const FamilyDef& family = find_family("push-bisect");
  BatchPlan plan;
  plan.family = &family;
  plan.trial = family.configure(file.section("push-bisect"), {});
  plan.backends = {builtin_backends().names().front()};
  plan.trials = 1;
  const std::vector<TrialRecord> records = run_batch(plan, builtin_backends());
  REQUIRE(records.size() == 1);
  const TrialRecord& r = records[0];
  CHECK(r.params["direction_deg"] == 180.0);
  REQUIRE(r.success);
  const double survived = *r.metrics.at("survived_force"), fell = *r.metrics.at("fall_force");
  CHECK(survived < fell);
  CHECK(fell - survived <= 200.0);
  // 0 N, 1600 N, then halvings down to 200 N: 1 + 1 + 3 runs with one start each.
  CHECK(*r.metrics.at("runs") == 5.0);
  for (const auto& probe : r.details["probes"]) {
    const double f = probe["force"].get<double>();
    CHECK(probe["survived"].get<bool>() == (f <= survived));
  }
  CHECK(r.report["success"] == true);
}

TEST_CASE("a trial whose physics blows up is a failed record, and the batch goes on", "[engine]") {
  // 1e5 N for 0.2 s throws the 90 kg walker past 50 m/s: the blow-up guard's bound.
  const RangesFile file = RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "walk-push": {
      "duration": 3.0, "push_start": [2.0, 2.0], "push_duration": [0.2, 0.2], "force": [100000, 100000],
      "direction_deg": [0, 0]}})",
                                            "r.json");
  const std::vector<TrialRecord> records = two_trials("walk-push", file);
  REQUIRE(records.size() == 2);
  for (const TrialRecord& r : records) {
    CHECK_FALSE(r.success);
    CHECK_FALSE(r.fell);
    REQUIRE(r.report["simulation_error"].is_string());
    CHECK_THAT(r.report["simulation_error"].get<std::string>(), Contains("the physics blew up"));
    CHECK_FALSE(r.metrics.at("mean_speed").has_value());
  }
  CHECK_THAT(summary_tables(records), Contains("2 trials ended when the physics blew up"));
}

TEST_CASE("footsteps draws bounded plans and judges every step against the tolerance", "[engine]") {
  // Four steps from 5 s; lengths wander by up to 0.1 m a step within [0.3, 0.45].
  const auto ranges = [](const std::string& tolerance) {
    return RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "footsteps": {
      "duration": 8.5, "steps": 4, "length": [0.3, 0.45], "length_change": [-0.1, 0.1],
      "width": [0.2, 0.2], "width_change": [0, 0], "tolerance": )" + tolerance + "}}",
                             "r.json");
  };
  const FamilyDef& family = find_family("footsteps");
  BatchPlan plan;
  plan.family = &family;
  plan.backends = {builtin_backends().names().front()};
  plan.trials = 2;
  plan.jobs = 2;
  plan.trial = family.configure(ranges("1.0").section("footsteps"), {});
  const std::vector<TrialRecord> loose = run_batch(plan, builtin_backends());
  plan.trial = family.configure(ranges("0.0001").section("footsteps"), {});
  const std::vector<TrialRecord> tight = run_batch(plan, builtin_backends());
  REQUIRE(loose.size() == 2);
  REQUIRE(tight.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const TrialRecord& r = loose[i];
    INFO("trial " << i);
    CHECK_FALSE(r.fell);
    REQUIRE(r.params["plan"].size() == 4);
    double previous = 0.385;
    for (const auto& step : r.params["plan"]) {
      const double length = step[0].get<double>();
      CHECK(length >= 0.3);
      CHECK(length <= 0.45);
      CHECK(std::abs(length - previous) <= 0.1 + 1e-12);
      CHECK(step[1].get<double>() == 0.2);
      previous = length;
    }
    REQUIRE(r.details["misses"].size() == 4);
    double largest = 0.0;
    for (const auto& m : r.details["misses"]) largest = std::max(largest, m.get<double>());
    CHECK(*r.metrics.at("largest_miss_cm") == Approx(100.0 * largest));
    CHECK(r.success);  // every miss is under a metre
    CHECK_FALSE(tight[i].success);  // no landing is within 0.1 mm
    CHECK(*tight[i].metrics.at("within_tolerance_pct") == 0.0);
    CHECK(tight[i].params == r.params);  // the tolerance draws nothing
    // The replay asks for the same four steps.
    std::size_t n = 0;
    for (std::size_t at = r.replay.find("--footstep "); at != std::string::npos; at = r.replay.find("--footstep ", at + 1))
      ++n;
    CHECK(n == 4);
  }
  CHECK(loose[0].params != loose[1].params);
  CHECK_THAT(summary_tables(loose), Contains("Landing miss over all requested steps"));
}

TEST_CASE("footsteps-manoeuvre stops before it turns on the spot, turns one way, and walks again", "[engine]") {
  const RangesFile ranges = RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "footsteps-manoeuvre": {
      "duration": 13, "steps": 10, "draw": "manoeuvre", "length": [0.2, 0.3], "length_change": [-0.1, 0.1],
      "width": [0.2, 0.2], "width_change": [0, 0], "turn": [-0.1, 0.1],
      "walk_steps": [1, 2], "spot_steps": [2, 3], "spot_turn": [0.2, 0.3], "tolerance": 1.0}})",
                                              "r.json");
  const std::vector<TrialRecord> records = two_trials("footsteps-manoeuvre", ranges);
  REQUIRE(records.size() == 2);
  for (const TrialRecord& r : records) {
    INFO("trial " << r.trial);
    REQUIRE(r.params["plan"].size() == 10);
    double previous_length = 0.3;  // the walk's own 0.385 m, held within the length range
    double spot_way = 0.0;         // the way the current spot turn turns: 0 when walking
    int spot_steps = 0;
    for (const auto& step : r.params["plan"]) {
      const double length = step[0].get<double>(), turn = step[2].get<double>();
      CHECK(step[1].get<double>() == 0.2);
      CHECK(std::abs(length - previous_length) <= 0.1 + 1e-12);
      if (length == 0.0 && turn != 0.0) {  // on the spot: only once stopped, one way, within the range
        CHECK(previous_length == 0.0);
        CHECK(std::abs(turn) >= 0.2);
        CHECK(std::abs(turn) <= 0.3);
        if (spot_way != 0.0) CHECK(turn * spot_way > 0.0);
        spot_way = turn > 0.0 ? 1.0 : -1.0;
        ++spot_steps;
      } else {
        CHECK(std::abs(turn) <= 0.1);
        spot_way = 0.0;
      }
      previous_length = length;
    }
    CHECK(spot_steps >= 2);  // 10 steps hold a walk, a stop and a spot turn
    CHECK(r.details["misses"].size() == 10);
  }
  CHECK(records[0].params != records[1].params);
}

TEST_CASE("footsteps-manoeuvre-hard turns on the spot straight from a short moving step and restarts at a drawn length", "[engine]") {
  const RangesFile ranges = RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "footsteps-manoeuvre-hard": {
      "duration": 16, "steps": 14, "draw": "manoeuvre", "length": [0.2, 0.3], "length_change": [-0.1, 0.1],
      "width": [0.2, 0.2], "width_change": [0, 0], "walk_steps": [2, 2], "spot_steps": [2, 2],
      "spot_turn": [0.2, 0.3], "spot_entry": [0.05, 0.08], "restart": [0.25, 0.3], "tolerance": 1.0}})",
                                              "r.json");
  const std::vector<TrialRecord> records = two_trials("footsteps-manoeuvre-hard", ranges);
  REQUIRE(records.size() == 2);
  for (const TrialRecord& r : records) {
    INFO("trial " << r.trial);
    const auto& steps = r.params["plan"];
    REQUIRE(steps.size() == 14);
    int entries = 0, restarts = 0;
    for (std::size_t k = 1; k < steps.size(); ++k) {
      const double length = steps[k][0].get<double>(), turn = steps[k][2].get<double>();
      const double before = steps[k - 1][0].get<double>(), turn_before = steps[k - 1][2].get<double>();
      const bool spot = length == 0.0 && turn != 0.0, spot_before = before == 0.0 && turn_before != 0.0;
      if (spot && !spot_before) {  // entered from a moving step of the drawn length, not from rest
        CHECK(before >= 0.05);
        CHECK(before <= 0.08);
        ++entries;
      }
      if (!spot && spot_before) {  // the walk restarts at once at the drawn length
        CHECK(length >= 0.25);
        CHECK(length <= 0.3);
        ++restarts;
      }
    }
    CHECK(entries >= 2);  // walk 2, stop 2-3, spot 2: a cycle of 6-7 steps
    CHECK(restarts >= 1);
  }
  CHECK(records[0].params != records[1].params);
}

TEST_CASE("footsteps-aside steps sideways one way or backward from standing, and walks again", "[engine]") {
  const RangesFile ranges = RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "footsteps-aside": {
      "duration": 30, "steps": 30, "draw": "aside", "length": [0.2, 0.3], "length_change": [-0.1, 0.1],
      "width": [0.2, 0.2], "width_change": [0, 0], "walk_steps": [2, 2], "aside_steps": [3, 3],
      "aside_width": [0.3, 0.34], "narrow_width": [0.12, 0.14], "back_steps": [2, 2], "back_length": [-0.15, -0.1],
      "tolerance": 1.0}})",
                                              "r.json");
  const std::vector<TrialRecord> records = two_trials("footsteps-aside", ranges);
  REQUIRE(records.size() == 2);
  int asides = 0, backs = 0;
  for (const TrialRecord& r : records) {
    INFO("trial " << r.trial);
    const auto& steps = r.params["plan"];
    REQUIRE(steps.size() == 30);
    for (std::size_t k = 1; k < steps.size(); ++k) {
      const double length = steps[k][0].get<double>(), width = steps[k][1].get<double>();
      const double before = steps[k - 1][0].get<double>(), width_before = steps[k - 1][1].get<double>();
      if (length < 0.0) {  // a back step comes from standing or another back step, at its drawn length
        CHECK(length >= -0.15);
        CHECK(length <= -0.1);
        CHECK(before <= 0.0);
        ++backs;
      }
      if (width != 0.2) {  // a side step is on the spot, wide and narrow by turns, from standing
        CHECK(length == 0.0);
        CHECK(before <= 0.0);
        const bool wide = width >= 0.3 && width <= 0.34, narrow = width >= 0.12 && width <= 0.14;
        CHECK((wide || narrow));
        if (width_before != 0.2) CHECK((width_before >= 0.3) != wide);
        ++asides;
      }
      if (length > 0.0 && before <= 0.0) CHECK(length <= 0.1);  // the walk restarts at the rate
      if (length >= 0.0 && before > 0.0) CHECK(length >= before - 0.1 - 1e-12);  // and slows at it
    }
    CHECK(steps.back()[0].get<double>() == 0.0);  // the plan ends standing
  }
  // Two trials of 3-4 cycles with even odds: both kinds come up.
  CHECK(asides >= 3);
  CHECK(backs >= 2);
  CHECK(records[0].params != records[1].params);
}

TEST_CASE("footsteps-manoeuvre refuses an unknown draw and spot turns past the walk's per-step bound") {
  const auto configure = [](const std::string& section) {
    const RangesFile f = RangesFile::parse(
        R"({"schema": "soccerbiped.eval-ranges/1", "footsteps-manoeuvre": {"duration": 30, "steps": 20,
            "length": [0.2, 0.45], "length_change": [-0.15, 0.15], "width": [0.2, 0.2], "width_change": [0, 0],
            "walk_steps": [2, 5], "spot_steps": [2, 4], "tolerance": 0.03, )" +
            section + "}}",
        "r.json");
    find_family("footsteps-manoeuvre").configure(f.section("footsteps-manoeuvre"), {});
  };
  CHECK_NOTHROW(configure(R"("draw": "manoeuvre", "spot_turn": [0.2, 0.39])"));
  CHECK_THROWS_WITH(configure(R"("draw": "manouvre", "spot_turn": [0.2, 0.39])"),
                    Equals("r.json: /footsteps-manoeuvre/draw: must be wander, fresh, manoeuvre or aside, got manouvre"));
  CHECK_THROWS_WITH(configure(R"("draw": "manoeuvre", "spot_turn": [0.2, 3.0])"),
                    Contains("/footsteps-manoeuvre/spot_turn"));
  // A spot turn from a step longer than the rate would change the length past it.
  CHECK_NOTHROW(configure(R"("draw": "manoeuvre", "spot_turn": [0.2, 0.39], "spot_entry": [0.05, 0.15])"));
  CHECK_THROWS_WITH(configure(R"("draw": "manoeuvre", "spot_turn": [0.2, 0.39], "spot_entry": [0.05, 0.3])"),
                    Contains("/footsteps-manoeuvre/spot_entry"));
  CHECK_THROWS_WITH(configure(R"("draw": "manoeuvre", "spot_turn": [0.2, 0.39], "restart": [0.2, 0.9])"),
                    Contains("/footsteps-manoeuvre/restart"));
}

TEST_CASE("footsteps rejects a fractional step count and a run too short for its steps") {
  const auto configure = [](const std::string& section) {
    const RangesFile f = RangesFile::parse(
        R"({"schema": "soccerbiped.eval-ranges/1", "footsteps": {"length": [0.2, 0.55], "length_change": [-0.08, 0.08],
            "width": [0.2, 0.2], "width_change": [0, 0], "tolerance": 0.03, )" +
            section + "}}",
        "r.json");
    find_family("footsteps").configure(f.section("footsteps"), {});
  };
  CHECK_NOTHROW(configure(R"("duration": 20, "steps": 20)"));
  CHECK_THROWS_WITH(configure(R"("duration": 20, "steps": 2.5)"),
                    Equals("r.json: /footsteps/steps: must be a whole number in [1, 200], got 2.5"));
  CHECK_THROWS_WITH(configure(R"("duration": 10, "steps": 20)"),
                    Equals("r.json: /footsteps/duration: 10 s is too short for 20 steps (at least 20 s)"));
}

TEST_CASE("walk-speed cycles its speeds and judges the settled mean speed against the tolerance", "[engine]") {
  // Short runs: 6 s, the speed taken over 4-6 s; 0.9 m/s is the walk's own
  // speed, 2.5 m/s one it cannot reach, so one trial passes and one fails.
  const RangesFile file = RangesFile::parse(R"({"schema": "soccerbiped.eval-ranges/1", "walk-speed": {
      "duration": 6, "window_start": 4, "speeds": [0.9, 2.5], "tolerance": 0.15}})",
                                            "r.json");
  const FamilyDef& family = find_family("walk-speed");
  BatchPlan plan;
  plan.family = &family;
  plan.trial = family.configure(file.section("walk-speed"), {});
  plan.backends = {builtin_backends().names().front()};
  plan.trials = 3;
  const std::vector<TrialRecord> records = run_batch(plan, builtin_backends());
  REQUIRE(records.size() == 3);
  CHECK(records[0].params["speed"] == 0.9);
  CHECK(records[1].params["speed"] == 2.5);
  CHECK(records[2].params["speed"] == 0.9);
  for (const TrialRecord& r : records) {
    REQUIRE_FALSE(r.fell);
    const double speed = *r.metrics.at("speed"), error = *r.metrics.at("speed_error");
    CHECK(error == Approx(speed / r.params["speed"].get<double>() - 1.0));
    CHECK(r.success == (std::abs(error) <= 0.15));
    CHECK_THAT(r.replay, Contains("--speed " + std::string(r.params["speed"] == 0.9 ? "0.9" : "2.5")));
  }
  CHECK(records[0].success);
  CHECK_FALSE(records[1].success);
  CHECK(*records[1].metrics.at("speed") < 2.0);
}

TEST_CASE("walk-speed rejects a window after the run and a speed beyond the walk's commands") {
  const auto configure = [](const std::string& section, RunSettings settings = {}) {
    const RangesFile f = RangesFile::parse(
        R"({"schema": "soccerbiped.eval-ranges/1", "walk-speed": {"tolerance": 0.05, )" + section + "}}", "r.json");
    find_family("walk-speed").configure(f.section("walk-speed"), settings);
  };
  CHECK_NOTHROW(configure(R"("duration": 60, "window_start": 40, "speeds": [0.5, 1.3])"));
  CHECK_THROWS_WITH(configure(R"("duration": 60, "window_start": -1, "speeds": [0.5])"),
                    Equals("r.json: /walk-speed/window_start: must be >= 0 s, got -1"));
  CHECK_THROWS_WITH(configure(R"("duration": 30, "window_start": 40, "speeds": [0.5])"),
                    Equals("r.json: /walk-speed/duration: 30 s ends before the speed window starts (40 s)"));
  RunSettings short_run;
  short_run.duration = 20.0;
  CHECK_THROWS_WITH(configure(R"("duration": 60, "window_start": 40, "speeds": [0.5])", short_run),
                    Equals("--duration: 20 s ends before the speed window starts (40 s)"));
  CHECK_THROWS_WITH(configure(R"("duration": 60, "window_start": 40, "speeds": [0.5, 4])"),
                    StartsWith("r.json: /walk-speed/speeds/1: "));
  CHECK_THROWS_WITH(configure(R"("duration": 60, "window_start": 40, "speeds": [])"),
                    StartsWith("r.json: /walk-speed/speeds: "));
}

namespace {

// The footstep dribble's issue bars on a fixed subset: the first `trials`
// starts of seed 1 of `family`, on ODE and Bullet, with the shipped skill file.
struct DribbleTally {
  int scored = 0;        // success: a goal, no fall
  int within_2m = 0;     // of the scored, the ball within 2 m of the COM from the first touch on
  std::vector<double> max_ball_com;
};

std::map<std::string, DribbleTally> footstep_dribble_subset(const std::string& family_name, int trials) {
  const FamilyDef& family = find_family(family_name);
  BatchPlan plan;
  plan.family = &family;
  plan.trial = family.configure(RangesFile::builtin().section(family_name), {});
  plan.backends = {"ode", "bullet"};
  plan.trials = trials;
  plan.base_seed = 1;
  plan.jobs = 2;
  plan.overrides.balance = "capture-point";
  load_override_files("", SOCCERBIPED_SOURCE_DATA_DIR "/controllers/dribble_footstep.json", &plan.overrides);
  std::map<std::string, DribbleTally> tally;
  for (const TrialRecord& r : run_batch(plan, builtin_backends())) {
    DribbleTally& t = tally[r.backend];
    if (!r.success) continue;
    ++t.scored;
    const double d = r.metrics.at("max_ball_com").value();
    t.max_ball_com.push_back(d);
    if (d <= 2.0) ++t.within_2m;
  }
  return tally;
}

}  // namespace

TEST_CASE("the footstep dribble scores 19 of the first 20 dribble starts with the ball kept within 2 m", "[engine][.slow]") {
  // Issue bars: >= 95% scored without a fall; in >= 90% of the scored the
  // ball within 2 m of the COM, the median largest distance <= 1.5 m.
  const auto tally = footstep_dribble_subset("dribble", 20);
  REQUIRE(tally.size() == 2);
  for (const auto& [backend, t] : tally) {
    INFO(backend << ": " << t.scored << " of 20 scored without a fall");
    CHECK(t.scored >= 19);
    REQUIRE(t.scored > 0);
    CHECK(t.within_2m >= 0.9 * t.scored);
    CHECK(median(t.max_ball_com) <= 1.5);
  }
}

TEST_CASE("the footstep dribble scores 18 of the first 20 moving-ball starts", "[engine][.slow]") {
  // Issue bar: >= 90% of rolling balls (0.5-2 m/s) scored.
  const auto tally = footstep_dribble_subset("moving-ball", 20);
  REQUIRE(tally.size() == 2);
  for (const auto& [backend, t] : tally) {
    INFO(backend << ": " << t.scored << " of 20 scored");
    CHECK(t.scored >= 18);
  }
}
