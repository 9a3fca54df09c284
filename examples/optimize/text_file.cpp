#include "text_file.hpp"

#include <fstream>
#include <sstream>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::optimize {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& asked_by, const char* reason) {
  if (asked_by.empty()) throw DataError(path.string(), "", reason);
  throw DataError(asked_by, path.string(), reason);
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path, const std::string& asked_by) {
  std::ifstream in(path);
  if (!in) refuse(path, asked_by, "cannot open file for reading");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text_file(const std::filesystem::path& path, const std::string& text, const std::string& asked_by) {
  std::ofstream out(path);
  if (!out) refuse(path, asked_by, "cannot open file for writing");
  out << text;
}

}  // namespace soccerbiped::optimize
