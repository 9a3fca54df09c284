#pragma once
// The viewer's camera: a pinhole looking from an eye point at a target, world
// z up. One header shared by the renderer (which loads these matrices into
// OpenGL) and the screenshot test (which projects the model with them), so
// both agree to the pixel.

#include <cmath>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soccerbiped::viewer {

struct ViewCamera {
  Eigen::Vector3d eye_W{-3.0, -4.0, 1.8};    ///< camera position [m], W
  Eigen::Vector3d target_W{0.0, 0.0, 0.8};   ///< point looked at [m], W
  double fov_y = 40.0 * M_PI / 180.0;        ///< vertical field of view [rad]
  double near_clip = 0.05, far_clip = 300.0; ///< [m]
};

/// World → camera (eye) transform, OpenGL convention: the camera looks down
/// its −z, y up on screen. Column-major, as glLoadMatrixd wants it.
inline Eigen::Matrix4d view_matrix(const ViewCamera& c) {
  const Eigen::Vector3d f = (c.target_W - c.eye_W).normalized();
  // Looking straight down or up: pick world x as the screen's up instead of z.
  const Eigen::Vector3d up = std::abs(f.z()) > 0.999 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye_W);
  m(1, 3) = -u.dot(c.eye_W);
  m(2, 3) = f.dot(c.eye_W);
  return m;
}

/// Camera → clip space (gluPerspective) for a viewport of aspect width/height.
inline Eigen::Matrix4d projection_matrix(const ViewCamera& c, double aspect) {
  const double t = 1.0 / std::tan(0.5 * c.fov_y);
  const double n = c.near_clip, f = c.far_clip;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

/// Pixel of a world point in a width × height image: x from the left, y from
/// the top (image row order), in pixel units with (0.5, 0.5) the centre of
/// the top-left pixel. Empty for points behind the camera.
inline std::optional<Eigen::Vector2d> project_to_pixel(const ViewCamera& c, int width, int height,
                                                       const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip = projection_matrix(c, double(width) / height) * view_matrix(c) * p_W.homogeneous();
  if (clip.w() <= 1e-9) return std::nullopt;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return Eigen::Vector2d(0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height);
}

/// The ray from the eye through pixel (x, y) (same convention): unit direction, W.
inline Eigen::Vector3d pixel_ray_W(const ViewCamera& c, int width, int height, double x, double y) {
  const Eigen::Vector2d ndc(2.0 * x / width - 1.0, 1.0 - 2.0 * y / height);
  const Eigen::Matrix4d inv = (projection_matrix(c, double(width) / height) * view_matrix(c)).inverse();
  const Eigen::Vector4d far_h = inv * Eigen::Vector4d(ndc.x(), ndc.y(), 1.0, 1.0);
  return (far_h.head<3>() / far_h.w() - c.eye_W).normalized();
}

/// Where the ray through pixel (x, y) meets the plane z = plane_z [m], W; empty
/// if it points away from the plane.
inline std::optional<Eigen::Vector3d> pixel_on_plane_W(const ViewCamera& c, int width, int height, double x, double y,
                                                       double plane_z = 0.0) {
  const Eigen::Vector3d d = pixel_ray_W(c, width, height, x, y);
  if (std::abs(d.z()) < 1e-9) return std::nullopt;
  const double s = (plane_z - c.eye_W.z()) / d.z();
  if (s <= 0) return std::nullopt;
  return c.eye_W + s * d;
}

/// The follow camera: looks at the biped's COM from a fixed offset (orbit
/// angle `azimuth` about z from behind-left, `elevation`, `distance`).
inline ViewCamera follow_camera(const Eigen::Vector3d& p_WCom, double azimuth, double elevation, double distance) {
  ViewCamera c;
  c.target_W = Eigen::Vector3d(p_WCom.x(), p_WCom.y(), 0.8);
  c.eye_W = c.target_W + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                                    std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  return c;
}

}  // namespace soccerbiped::viewer
