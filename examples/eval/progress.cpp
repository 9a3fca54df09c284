#include "progress.hpp"

#include <unistd.h>

#include <fmt/format.h>

namespace soccerbiped::eval {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

ProgressBar::ProgressBar(std::string label, int total, std::FILE* out, std::string unit)
    : label_(std::move(label)), total_(total), unit_(std::move(unit)), out_(out), terminal_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done) {
  if (total_ <= 0) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = static_cast<double>(done) / total_;
  const std::string eta = done > 0 ? clock_text(elapsed * (total_ - done) / done) : std::string("?");
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(out_, "\r%s [%s%s] %d/%d %s, %s elapsed, %s left ", label_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done, total_, unit_.c_str(),
                 clock_text(elapsed).c_str(), eta.c_str());
    std::fflush(out_);
    return;
  }
  const int decile = static_cast<int>(fraction * 10.0);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::fprintf(out_, "%s: %d/%d %s (%.0f%%), %s elapsed, %s left\n", label_.c_str(), done, total_, unit_.c_str(), 100.0 * fraction,
               clock_text(elapsed).c_str(), eta.c_str());
}

void ProgressBar::finish() {
  if (terminal_ && total_ > 0) std::fputc('\n', out_);
}

}  // namespace soccerbiped::eval
