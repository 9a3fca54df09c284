#pragma once
// A progress bar on standard error: redrawn in place on a terminal, a line
// every 10% otherwise (so logs of batch jobs stay readable).

#include <chrono>
#include <cstdio>
#include <string>

namespace soccerbiped::eval {

class ProgressBar {
 public:
  /// `unit` names what is counted ("trials", "evaluations").
  ProgressBar(std::string label, int total, std::FILE* out = stderr, std::string unit = "trials");
  /// `done` of `total` finished.
  void update(int done);
  /// Ends the bar's line on a terminal.
  void finish();

 private:
  std::string label_;
  int total_;
  std::string unit_;
  std::FILE* out_;
  bool terminal_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace soccerbiped::eval
