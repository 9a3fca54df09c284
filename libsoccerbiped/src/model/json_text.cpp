#include "soccerbiped/model/json_text.hpp"

#include <set>
#include <vector>

#include <fmt/format.h>

#include "model/json_reader.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {
namespace {

using nlohmann::json;

// Follows the parser through the document so that a refusal can name the
// JSON pointer of the value at fault: one frame per open object or array.
class DocumentWalk {
 public:
  explicit DocumentWalk(const std::string& source) : source_(source) {}

  bool on_event(int depth, json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        enter_child();
        if (depth >= kMaxJsonDepth) fail(fmt::format("nested deeper than {} levels", kMaxJsonDepth));
        frames_.push_back({event == json::parse_event_t::object_start, {}, "", 0});
        break;
      case json::parse_event_t::key: on_key(parsed.get<std::string>()); break;
      case json::parse_event_t::value:
        enter_child();
        leave_child();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        leave_child();
        break;
    }
    return true;  // keep every value
  }

 private:
  struct Frame {
    bool object = false;
    std::set<std::string> keys;  // of an object, so far
    std::string token;           // the member or element being read
    std::size_t elements = 0;    // of an array, so far
  };

  void on_key(const std::string& key) {
    Frame& f = frames_.back();
    f.token = detail::escape_token(key);
    if (!f.keys.insert(key).second) fail(fmt::format("duplicate key '{}' (a key may appear once per object)", key));
  }
  void enter_child() {
    if (!frames_.empty() && !frames_.back().object) frames_.back().token = std::to_string(frames_.back().elements);
  }
  void leave_child() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().elements;
  }
  [[noreturn]] void fail(const std::string& reason) const {
    std::string path;
    for (const Frame& f : frames_) path += "/" + f.token;
    throw DataError(source_, path.empty() ? "/" : path, reason);
  }

  const std::string& source_;
  std::vector<Frame> frames_;
};

}  // namespace

namespace detail {

std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace detail

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  DocumentWalk walk(source);
  try {
    return json::parse(text, [&walk](int depth, json::parse_event_t event, json& parsed) {
      return walk.on_event(depth, event, parsed);
    });
  } catch (const json::parse_error& e) {
    throw DataError(source, "", fmt::format("malformed JSON at byte {}: {}", e.byte, e.what()));
  } catch (const json::out_of_range& e) {  // a number past double's range (e.g. 1e999)
    throw DataError(source, "", fmt::format("number out of range: {}", e.what()));
  } catch (const json::exception& e) {
    throw DataError(source, "", fmt::format("not readable JSON: {}", e.what()));
  }
}

}  // namespace soccerbiped
