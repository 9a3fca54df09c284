#pragma once
// Draws a Scene with fixed-function OpenGL (lit triangles from client-side
// vertex arrays, blending, stencilled planar shadows): what Mesa's software
// rasteriser runs fast and the same under Xvfb as on a desktop.

#include <vector>

#include "scene.hpp"
#include "soccerbiped/model/character_model.hpp"
#include "view_camera.hpp"

namespace soccerbiped::viewer {

/// Triangles with per-vertex normals and (optionally) colours, in some frame.
struct Mesh {
  std::vector<float> xyz, normal, rgba;  ///< 3, 3 and 4 floats per vertex; rgba empty: one colour
  std::size_t vertices() const { return xyz.size() / 3; }
};

class Renderer {
 public:
  /// Builds the meshes of every body of `model` from its collision shapes
  /// (in the body frames). Needs a current OpenGL context.
  explicit Renderer(const CharacterModel& model);

  /// Draws `scene` seen by `camera` into the bound framebuffer of
  /// width × height pixels.
  void draw(const Scene& scene, const ViewCamera& camera, int width, int height) const;

 private:
  void draw_sky() const;
  void draw_ground(const Scene& scene, const ViewCamera& camera) const;
  void draw_bodies(const std::vector<BodyPose>& poses, bool own_colours, bool skip_root = false) const;
  void draw_ball(const BodyPose& pose, double radius, bool colours) const;
  void draw_casters(const Scene& scene) const;
  void draw_arrow(const Arrow& arrow) const;
  void draw_solid(const Solid& solid) const;

  int root_ = 0;
  std::vector<Mesh> body_meshes_;  // per body, frame B
  std::vector<Rgba> body_colours_;
  Mesh unit_sphere_, unit_box_, unit_cylinder_, unit_cone_, ball_;
};

/// Meshes of the shapes (exposed for tests of their extents).
Mesh sphere_mesh(const Eigen::Vector3d& center, double radius, int slices, int stacks);
Mesh capsule_mesh(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int slices, int stacks);
Mesh box_mesh(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents);

}  // namespace soccerbiped::viewer
