#pragma once
// An 8-bit RGB image in row order (top row first) and its PNG file form
// (libpng). The viewer writes screenshots and frames with it; the viewer's
// test reads them back.

#include <cstdint>
#include <string>
#include <vector>

namespace soccerbiped::viewer {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width·height·3 bytes, rows top to bottom

  const std::uint8_t* pixel(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

/// Writes `image` as a PNG. Throws DataError (source `option`, e.g.
/// "--screenshot") naming the file if it cannot be written.
void write_png(const RgbImage& image, const std::string& path, const std::string& option);

/// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws DataError naming the
/// file if it cannot be read or is not such a PNG.
RgbImage read_png(const std::string& path);

}  // namespace soccerbiped::viewer
