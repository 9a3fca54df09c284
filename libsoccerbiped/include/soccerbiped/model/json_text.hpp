#pragma once
/// @file
/// JSON text parsed the one way every loader of the library parses it.

#include <string>

#include <nlohmann/json.hpp>

namespace soccerbiped {

/// Objects and arrays nested deeper than this are refused: no data file of
/// the library comes near, and a bound keeps every walk over a document from
/// recursing without end.
constexpr int kMaxJsonDepth = 64;

/// Parses JSON text. Every way it can be bad fails with DataError(source,
/// path, reason), never with the JSON library's own exceptions: malformed
/// text (with its byte position), a number outside double's range, a key
/// given twice in one object (path: where the second one is), nesting deeper
/// than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

}  // namespace soccerbiped
