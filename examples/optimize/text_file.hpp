#pragma once

#include <filesystem>
#include <string>

namespace soccerbiped::optimize {

// Whole text files in and out of the optimiser. A file that cannot be opened
// is a DataError that leads with `asked_by` (the option or the study file and
// JSON path that named it), then the file: "--out: DIR/best.json: cannot open
// file for writing". With `asked_by` empty the file leads.
std::string read_text_file(const std::filesystem::path& path, const std::string& asked_by = "");
void write_text_file(const std::filesystem::path& path, const std::string& text, const std::string& asked_by);

}  // namespace soccerbiped::optimize
