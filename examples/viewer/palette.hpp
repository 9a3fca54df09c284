#pragma once
// The viewer's colours, and the test's rule for telling the biped's pixels
// apart: the biped is the only thing drawn in saturated red-orange, and the
// lighting only scales a colour (no specular), so the ratios survive shading.

#include <cstdint>

namespace soccerbiped::viewer {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

namespace palette {
constexpr Rgba kBipedLeft{0.92f, 0.36f, 0.16f, 1.0f};   // left limbs, trunk
constexpr Rgba kBipedRight{0.78f, 0.24f, 0.13f, 1.0f};  // right limbs: a darker shade
constexpr Rgba kGhost{0.35f, 0.70f, 1.00f, 0.38f};      // target pose, translucent
constexpr Rgba kFieldLight{0.33f, 0.62f, 0.28f, 1.0f};  // mowing stripes
constexpr Rgba kFieldDark{0.29f, 0.56f, 0.25f, 1.0f};
constexpr Rgba kLine{0.95f, 0.95f, 0.92f, 1.0f};
constexpr Rgba kGoal{0.06f, 0.30f, 0.12f, 1.0f};        // the seed's dark-green goal
constexpr Rgba kBallLight{0.96f, 0.96f, 0.96f, 1.0f};
constexpr Rgba kBallDark{0.08f, 0.08f, 0.10f, 1.0f};
constexpr Rgba kForce{1.00f, 0.86f, 0.10f, 1.0f};       // ground force on the feet
constexpr Rgba kPush{0.85f, 0.20f, 0.85f, 1.0f};        // a push on the torso
constexpr Rgba kMarker{0.20f, 0.35f, 0.95f, 1.0f};      // replay: COM, heading
constexpr Rgba kSkyTop{0.46f, 0.62f, 0.82f, 1.0f};
constexpr Rgba kSkyHorizon{0.80f, 0.87f, 0.93f, 1.0f};
constexpr float kShadowAlpha = 0.35f;
}  // namespace palette

/// True for a pixel of the (real, opaque) biped: red clearly dominant.
inline bool looks_like_biped(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return r >= 40 && r >= 2 * g && 2 * r >= 5 * b;
}

/// True for a pixel of a lit ground-force arrow: yellow.
inline bool looks_like_force_arrow(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return r >= 90 && 10 * g >= 7 * r && 10 * g <= 11 * r && 3 * b <= g;
}

}  // namespace soccerbiped::viewer
