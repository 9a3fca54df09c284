#include "json_mutator.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

namespace soccerbiped::fuzz {
namespace {

using nlohmann::json;

// Every value of the tree, parents before children.
void collect(json& value, std::vector<json*>* out) {
  out->push_back(&value);
  if (value.is_structured())
    for (json& child : value) collect(child, out);
}

json edge_number(std::size_t k, double x) {
  switch (k % 16) {
    case 0: return 1e308;
    case 1: return -1e308;
    case 2: return 1e-308;
    case 3: return std::numeric_limits<double>::denorm_min();
    case 4: return 0.0;
    case 5: return -0.0;
    case 6: return std::numeric_limits<std::int64_t>::max();
    case 7: return std::numeric_limits<std::int64_t>::min();
    case 8: return std::numeric_limits<std::uint64_t>::max();
    case 9: return 2147483648LL;
    case 10: return -1;
    case 11: return -x;
    case 12: return x * 1e6;
    case 13: return x * 1e-6;
    case 14: return std::nextafter(x, 1e300);
    default: return 1e15;
  }
}

json wrong_type(std::size_t k) {
  switch (k % 8) {
    case 0: return nullptr;
    case 1: return true;
    case 2: return "text";
    case 3: return json::array();
    case 4: return json::object();
    case 5: return json::array({1, 2, 3});
    case 6: return json::array({json::array({0.1, 0.2}), "x"});
    default: return 7;
  }
}

json odd_string(std::size_t k, const std::string& s) {
  switch (k % 6) {
    case 0: return "";
    case 1: return std::string(10000, 'x');
    case 2: return s + s;
    case 3: return s.empty() ? std::string("\u00e9") : s.substr(0, s.size() / 2);
    case 4: return "\u00e9\u4e2d\U0001F600";
    default: return std::string("a\0b", 3);
  }
}

}  // namespace

std::string JsonMutator::mutate(const std::string& text) {
  std::string out = text;
  const std::size_t n = 1 + below(3);
  for (std::size_t i = 0; i < n; ++i) out = mutate_once(out);
  return out;
}

std::string JsonMutator::mutate_once(const std::string& text) {
  switch (below(10)) {
    case 0: return duplicate_key(text);
    case 1: return odd_number_literal(text);
    case 2: return mutate_bytes(text);
    default: return mutate_tree(text);
  }
}

std::string JsonMutator::mutate_tree(const std::string& text) {
  json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return mutate_bytes(text);
  std::vector<json*> nodes;
  collect(doc, &nodes);
  json& node = *nodes[below(nodes.size())];
  const std::size_t k = below(1000);
  switch (below(8)) {
    case 0:  // a number at the edges of what a double holds
      node = edge_number(k, node.is_number() ? node.get<double>() : 1.0);
      break;
    case 1: node = wrong_type(k); break;
    case 2:  // a member or element gone
      if (node.is_object() && !node.empty()) node.erase(std::next(node.begin(), static_cast<long>(below(node.size()))));
      else if (node.is_array() && !node.empty()) node.erase(below(node.size()));
      else node = nullptr;
      break;
    case 3:  // an element twice, or none
      if (node.is_array() && !node.empty() && k % 2) node.push_back(node[below(node.size())]);
      else if (node.is_structured()) node.clear();
      else node = json::array({node, node});
      break;
    case 4: {  // deep nesting
      const std::size_t depth = 1 + below(200);
      for (std::size_t i = 0; i < depth; ++i) node = k % 2 ? json::array({node}) : json{{"n", node}};
      break;
    }
    case 5:  // odd strings (names that do not exist, empty, long)
      node = odd_string(k, node.is_string() ? node.get<std::string>() : std::string());
      break;
    case 6:  // a member no format has
      if (node.is_object()) node["unknown_field"] = k;
      else node = edge_number(k, 1.0);
      break;
    default:  // a number nudged a little or a lot
      if (node.is_number()) node = node.get<double>() * std::ldexp(1.0, static_cast<int>(below(80)) - 40);
      else node = wrong_type(k);
      break;
  }
  // A string cut inside a UTF-8 sequence is written as is: invalid UTF-8 is
  // one more input the loaders must refuse.
  return doc.dump(below(2) ? -1 : 2, ' ', false, json::error_handler_t::ignore);
}

std::string JsonMutator::duplicate_key(const std::string& text) {
  std::vector<std::size_t> keys;  // positions of '"' that open a key
  for (std::size_t i = 0; i + 1 < text.size(); ++i)
    if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string::npos) break;
      std::size_t after = close + 1;
      while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after]))) ++after;
      if (after < text.size() && text[after] == ':') keys.push_back(i);
      i = close;
    }
  if (keys.empty()) return mutate_bytes(text);
  const std::size_t at = keys[below(keys.size())];
  const std::size_t close = text.find('"', at + 1);
  const std::string key = text.substr(at, close - at + 1);
  return text.substr(0, at) + key + ": " + (below(2) ? "0" : "\"again\"") + ", " + text.substr(at);
}

std::string JsonMutator::odd_number_literal(const std::string& text) {
  static const char* const kLiterals[] = {"1e999", "-1e999", "NaN", "Infinity", "-0", "0x1F", "1e-400", "00012",
                                          "18446744073709551616", "-9223372036854775809", "1.", ".5", "+1", "1e",
                                          "123456789012345678901234567890"};
  std::vector<std::size_t> starts;  // first characters of number literals
  for (std::size_t i = 0; i < text.size(); ++i)
    if ((std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-') &&
        (i == 0 || std::string(" :[,\n").find(text[i - 1]) != std::string::npos))
      starts.push_back(i);
  if (starts.empty()) return mutate_bytes(text);
  const std::size_t at = starts[below(starts.size())];
  std::size_t end = at;
  while (end < text.size() && std::string("+-.eE0123456789").find(text[end]) != std::string::npos) ++end;
  return text.substr(0, at) + kLiterals[below(std::size(kLiterals))] + text.substr(end);
}

std::string JsonMutator::mutate_bytes(const std::string& text) {
  std::string out = text;
  if (out.empty()) return "{";
  const std::size_t at = below(out.size());
  const std::size_t span = 1 + below(std::min<std::size_t>(64, out.size() - at));
  switch (below(6)) {
    case 0: out[at] = static_cast<char>(out[at] ^ (1u << below(8))); break;
    case 1: out.insert(at, 1, static_cast<char>(below(256))); break;
    case 2: out.erase(at, span); break;
    case 3: out.insert(at, out.substr(at, span)); break;
    case 4: out.resize(at); break;
    default: out.insert(at, std::string(1 + below(300), below(2) ? '[' : '{')); break;
  }
  return out;
}

}  // namespace soccerbiped::fuzz
