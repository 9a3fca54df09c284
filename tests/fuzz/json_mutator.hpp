#pragma once
// Mutations of a JSON document for the loader fuzz harness: in the parsed
// tree (numbers at the edges of double, wrong types, deleted, duplicated and
// unknown members, deep nesting, odd strings) and in the text (duplicate keys,
// number literals JSON or double cannot hold, bytes flipped, inserted, cut).

#include <cstdint>
#include <random>
#include <string>

namespace soccerbiped::fuzz {

class JsonMutator {
 public:
  explicit JsonMutator(std::uint64_t seed) : rng_(seed) {}

  /// `text` with 1–3 mutations applied; the same sequence for the same seed.
  std::string mutate(const std::string& text);

 private:
  std::string mutate_once(const std::string& text);
  std::string mutate_tree(const std::string& text);
  std::string duplicate_key(const std::string& text);
  std::string odd_number_literal(const std::string& text);
  std::string mutate_bytes(const std::string& text);

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

  std::mt19937_64 rng_;
};

}  // namespace soccerbiped::fuzz
