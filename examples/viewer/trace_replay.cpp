#include "trace_replay.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::viewer {
namespace {

// The columns a replay reads; any others (velocities, phase, ...) are skipped.
enum Column { kTime, kComX, kComY, kComZ, kHeading, kPelvisZ, kGrfL, kGrfR, kBallX, kBallY, kBallZ, kTask,
              kLAnkleX, kLAnkleY, kLAnkleZ, kRAnkleX, kRAnkleY, kRAnkleZ, kColumnCount };
constexpr const char* kColumnNames[kColumnCount] = {
    "time", "com_x", "com_y", "com_z", "heading", "pelvis_z", "grf_left_z", "grf_right_z", "ball_x", "ball_y",
    "ball_z", "task", "lankle_x", "lankle_y", "lankle_z", "rankle_x", "rankle_y", "rankle_z"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

const TraceSample& Trace::at(double time) const {
  auto it = std::upper_bound(samples.begin(), samples.end(), time,
                             [](double t, const TraceSample& s) { return t < s.time; });
  return it == samples.begin() ? samples.front() : *(it - 1);
}

Trace read_trace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError("--replay", path, "cannot open file for reading");
  std::string line;
  if (!std::getline(in, line)) throw DataError("--replay", path, "empty file (expected a --trace CSV)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  int index[kColumnCount];
  for (int c = 0; c < kColumnCount; ++c) {
    const auto it = std::find(header.begin(), header.end(), kColumnNames[c]);
    if (it == header.end())
      throw DataError("--replay", path,
                      fmt::format("line 1: no '{}' column: not a trace written by --trace", kColumnNames[c]));
    index[c] = static_cast<int>(it - header.begin());
  }

  Trace trace;
  trace.path = path;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    if (f.size() < header.size())
      throw DataError("--replay", path,
                      fmt::format("line {}: {} fields, the header has {}", line_no, f.size(), header.size()));
    auto number = [&](int c, bool optional) -> std::optional<double> {
      const std::string& s = f[index[c]];
      if (s.empty() && optional) return std::nullopt;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw DataError("--replay", path,
                        fmt::format("line {}: column '{}': '{}' is not a number", line_no, kColumnNames[c], s));
      return v;
    };
    TraceSample s;
    s.time = *number(kTime, false);
    s.p_WCom = {*number(kComX, false), *number(kComY, false), *number(kComZ, false)};
    s.heading = *number(kHeading, false);
    s.pelvis_z = *number(kPelvisZ, false);
    s.grf_z[0] = *number(kGrfL, false);
    s.grf_z[1] = *number(kGrfR, false);
    s.p_WAnkle[0] = {*number(kLAnkleX, false), *number(kLAnkleY, false), *number(kLAnkleZ, false)};
    s.p_WAnkle[1] = {*number(kRAnkleX, false), *number(kRAnkleY, false), *number(kRAnkleZ, false)};
    const auto bx = number(kBallX, true), by = number(kBallY, true), bz = number(kBallZ, true);
    if (bx && by && bz) s.p_WBall = Eigen::Vector3d(*bx, *by, *bz);
    s.task = f[index[kTask]];
    if (!trace.samples.empty() && s.time < trace.samples.back().time)
      throw DataError("--replay", path, fmt::format("line {}: time {} goes backwards", line_no, s.time));
    trace.samples.push_back(std::move(s));
  }
  if (trace.samples.empty()) throw DataError("--replay", path, "the trace has a header but no rows");
  return trace;
}

}  // namespace soccerbiped::viewer
