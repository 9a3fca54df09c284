#include "trial_seed.hpp"

namespace soccerbiped::eval {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio

// FNV-1a: a fixed, portable hash of the family name (std::hash is neither).
std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

std::uint64_t mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t TrialRng::next() {
  state_ += kGolden;
  return mix64(state_);
}

double TrialRng::uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double TrialRng::uniform(double lower, double upper) {
  if (lower == upper) return lower;
  return lower + (upper - lower) * uniform01();
}

TrialRng trial_rng(std::uint64_t base_seed, std::string_view family, std::uint64_t index) {
  // Each input goes through the mix before the next is folded in, so nearby
  // seeds and indices give unrelated streams.
  std::uint64_t s = mix64(base_seed + kGolden);
  s = mix64(s ^ fnv1a64(family));
  s = mix64(s ^ (index * kGolden + 1));
  return TrialRng(s);
}

}  // namespace soccerbiped::eval
