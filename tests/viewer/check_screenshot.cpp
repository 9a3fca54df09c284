// Checks soccerbiped-view screenshots of a known state against the model.
//
// It runs the same walk to the same time itself, projects every collision
// shape of every body with the viewer's camera math (view_camera.hpp), and
// asserts: the image is not blank; the biped's pixels (its own colour, see
// palette.hpp) lie inside the projected bounding box and fill most of it; the
// ghost and the force arrows change the image when toggled off.
//
// Usage: soccerbiped_viewer_check TIME CAMERA FULL.png NO_GHOST.png NO_FORCES.png
// (CAMERA as for --camera). Exit status 0 when every check passes.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "example_cli.hpp"
#include "palette.hpp"
#include "rgb_image.hpp"
#include "scene.hpp"
#include "soccerbiped_programs/cli_values.hpp"
#include "soccerbiped_builtin_backends.hpp"
#include "view_camera.hpp"

using namespace soccerbiped;
using namespace soccerbiped::viewer;

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  if (!ok) ++failures;
}

struct Box2 {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void grow(double x, double y) {
    x0 = std::min(x0, x); y0 = std::min(y0, y);
    x1 = std::max(x1, x); y1 = std::max(y1, y);
  }
  bool empty() const { return x1 < x0; }
  bool contains(double x, double y, double margin) const {
    return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
  }
};

// The 8 corners of a cube of half-size h around c: its projection's bounding
// box contains that of a sphere of radius h at c (a perspective image of a
// convex hull is the hull of the corners' images).
void grow_cube(const ViewCamera& cam, int w, int h, const Eigen::Vector3d& c, double half, Box2* box) {
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner = c + half * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    if (const auto p = project_to_pixel(cam, w, h, corner)) box->grow(p->x(), p->y());
  }
}

Box2 projected_biped(const CharacterModel& m, const CharacterState& state, const ViewCamera& cam, int w, int h) {
  Box2 box;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const Eigen::Vector3d& p = state.bodies[b].p_WB;
    const Eigen::Quaterniond& q = state.bodies[b].q_WB;
    for (const Shape& s : m.bodies[b].shapes) {
      switch (s.type) {
        case Shape::Type::kSphere: grow_cube(cam, w, h, p + q * s.center_B, s.radius, &box); break;
        case Shape::Type::kCapsule:
          grow_cube(cam, w, h, p + q * s.from_B, s.radius, &box);
          grow_cube(cam, w, h, p + q * s.to_B, s.radius, &box);
          break;
        case Shape::Type::kBox:
          for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3d corner =
                s.center_B + s.half_extents.cwiseProduct(Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
            if (const auto px = project_to_pixel(cam, w, h, p + q * corner)) box.grow(px->x(), px->y());
          }
          break;
      }
    }
  }
  return box;
}

int changed_pixels(const RgbImage& a, const RgbImage& b) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.rgb[i + k]) - int(b.rgb[i + k])));
    if (d > 24) ++n;
  }
  return n;
}

template <typename Pred>
int count_pixels(const RgbImage& im, Pred pred) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (pred(p[0], p[1], p[2])) ++n;
    }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s TIME CAMERA FULL.png NO_GHOST.png NO_FORCES.png\n", argv[0]);
    return 2;
  }
  try {
    const double time = parse_number_list(argv[1], 1, "TIME")[0];
    const std::vector<double> c = parse_number_list(argv[2], 6, "CAMERA");
    ViewCamera cam;
    cam.eye_W = {c[0], c[1], c[2]};
    cam.target_W = {c[3], c[4], c[5]};
    const RgbImage full = read_png(argv[3]), no_ghost = read_png(argv[4]), no_forces = read_png(argv[5]);
    const int w = full.width, h = full.height;
    check(no_ghost.width == w && no_ghost.height == h && no_forces.width == w && no_forces.height == h,
          "the three screenshots have the same size");
    if (failures) return 1;

    // Not blank: many colours, and sky above ground.
    std::set<int> colours;
    for (std::size_t i = 0; i + 2 < full.rgb.size(); i += 3)
      colours.insert(full.rgb[i] << 16 | full.rgb[i + 1] << 8 | full.rgb[i + 2]);
    check(colours.size() > 200, "not blank: " + std::to_string(colours.size()) + " distinct colours");

    // The same run, to the same instant, as `soccerbiped-view --scenario walk`.
    Scenario scenario;
    examples::apply_common_options(examples::CommonOptions{}, builtin_backends(), &scenario);
    ScenarioRun run(scenario, builtin_backends());
    advance_run_to(run, time);
    const Box2 box = projected_biped(run.model(), run.state(), cam, w, h);
    check(!box.empty() && box.x0 >= 0 && box.y0 >= 0 && box.x1 <= w && box.y1 <= h,
          "the projected biped is inside the image");

    // The biped's pixels: all inside the projected box, and spanning most of it.
    Box2 seen;
    int inside = 0, outside = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = no_ghost.pixel(x, y);
        if (!looks_like_biped(p[0], p[1], p[2])) continue;
        (box.contains(x + 0.5, y + 0.5, 1.5) ? inside : outside)++;
        seen.grow(x + 0.5, y + 0.5);
      }
    std::printf("projected box x %.1f..%.1f y %.1f..%.1f; biped pixels x %.1f..%.1f y %.1f..%.1f (%d in, %d out)\n",
                box.x0, box.x1, box.y0, box.y1, seen.x0, seen.x1, seen.y0, seen.y1, inside, outside);
    check(inside > 0.02 * w * h, "the biped covers more than 2% of the image (" + std::to_string(inside) + " px)");
    check(outside == 0, "no biped-coloured pixel outside the projected box");
    int outside_full = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = full.pixel(x, y);
        if (looks_like_biped(p[0], p[1], p[2]) && !box.contains(x + 0.5, y + 0.5, 1.5)) ++outside_full;
      }
    check(outside_full == 0, "with the ghost too, no biped-coloured pixel outside the box");
    const double fill_x = (seen.x1 - seen.x0) / (box.x1 - box.x0), fill_y = (seen.y1 - seen.y0) / (box.y1 - box.y0);
    check(fill_x > 0.75 && fill_y > 0.75,
          "the biped's pixels span its projected box (" + std::to_string(fill_x) + ", " + std::to_string(fill_y) + ")");

    // Toggles.
    const int ghost_diff = changed_pixels(full, no_ghost), forces_diff = changed_pixels(full, no_forces);
    check(ghost_diff > 0.002 * w * h, "--ghost off changes " + std::to_string(ghost_diff) + " pixels");
    check(forces_diff > 0.0005 * w * h, "--forces off changes " + std::to_string(forces_diff) + " pixels");
    const int arrows_on = count_pixels(full, looks_like_force_arrow),
              arrows_off = count_pixels(no_forces, looks_like_force_arrow);
    check(arrows_on > 50 && arrows_off < 5,
          "force-arrow pixels: " + std::to_string(arrows_on) + " on, " + std::to_string(arrows_off) + " off");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("%s\n", failures ? "some checks FAILED" : "all checks passed");
  return failures ? 1 : 0;
}
