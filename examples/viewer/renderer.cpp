#include "renderer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <GL/gl.h>

namespace soccerbiped::viewer {
namespace {

// Light: a sun high on the camera's usual side, and a weak fill. The sum of
// ambient and diffuse stays near 1 so lit colours keep their ratios.
const Eigen::Vector3d kSunToward_W = Eigen::Vector3d(0.35, -0.45, 1.0).normalized();
constexpr float kAmbient = 0.30f, kSun = 0.68f, kFill = 0.14f;
constexpr double kGroundHalf = 100.0;   // ground drawn around the camera target [m]
constexpr double kTile = 5.0;           // mowing stripe width and ground tile [m]
constexpr double kLineHalfWidth = 0.06; // field lines are 12 cm wide [m]

void push(std::vector<float>& v, const Eigen::Vector3d& p) {
  v.push_back(static_cast<float>(p.x()));
  v.push_back(static_cast<float>(p.y()));
  v.push_back(static_cast<float>(p.z()));
}

void add_vertex(Mesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  push(m.xyz, p);
  push(m.normal, n);
}

void add_quad(Mesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
              const Eigen::Vector3d& d, const Eigen::Vector3d& na, const Eigen::Vector3d& nb,
              const Eigen::Vector3d& nc, const Eigen::Vector3d& nd) {
  // Counter-clockwise a, b, c, d seen from outside.
  add_vertex(m, a, na); add_vertex(m, b, nb); add_vertex(m, c, nc);
  add_vertex(m, a, na); add_vertex(m, c, nc); add_vertex(m, d, nd);
}

void append(Mesh& to, const Mesh& from) {
  to.xyz.insert(to.xyz.end(), from.xyz.begin(), from.xyz.end());
  to.normal.insert(to.normal.end(), from.normal.begin(), from.normal.end());
}

// A surface of revolution about z: rows of (ring radius, z, normal's radial and z parts).
struct Row { double r, z, nr, nz; };

Mesh revolve(const std::vector<Row>& rows, int slices) {
  Mesh m;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const Row& a = rows[i];
    const Row& b = rows[i + 1];
    for (int j = 0; j < slices; ++j) {
      const double p0 = 2.0 * M_PI * j / slices, p1 = 2.0 * M_PI * (j + 1) / slices;
      const Eigen::Vector3d u0(std::cos(p0), std::sin(p0), 0.0), u1(std::cos(p1), std::sin(p1), 0.0);
      auto at = [](const Row& r, const Eigen::Vector3d& u) { return Eigen::Vector3d(r.r * u.x(), r.r * u.y(), r.z); };
      auto nrm = [](const Row& r, const Eigen::Vector3d& u) {
        return Eigen::Vector3d(r.nr * u.x(), r.nr * u.y(), r.nz).normalized();
      };
      add_quad(m, at(a, u0), at(a, u1), at(b, u1), at(b, u0), nrm(a, u0), nrm(a, u1), nrm(b, u1), nrm(b, u0));
    }
  }
  return m;
}

std::vector<Row> hemisphere_rows(double radius, double z_offset, int stacks, bool top) {
  std::vector<Row> rows;
  for (int i = 0; i <= stacks; ++i) {
    // Bottom: latitude −π/2 → 0; top: 0 → π/2 (rows run upward in z).
    const double lat = top ? 0.5 * M_PI * i / stacks : -0.5 * M_PI + 0.5 * M_PI * i / stacks;
    rows.push_back({radius * std::cos(lat), z_offset + radius * std::sin(lat), std::cos(lat), std::sin(lat)});
  }
  return rows;
}

Mesh transformed(const Mesh& m, const Eigen::Quaterniond& q, const Eigen::Vector3d& t) {
  Mesh out;
  for (std::size_t i = 0; i < m.vertices(); ++i) {
    const Eigen::Vector3d p(m.xyz[3 * i], m.xyz[3 * i + 1], m.xyz[3 * i + 2]);
    const Eigen::Vector3d n(m.normal[3 * i], m.normal[3 * i + 1], m.normal[3 * i + 2]);
    add_vertex(out, q * p + t, q * n);
  }
  return out;
}

// A football: a sphere whose triangles near the 12 icosahedron vertices are
// dark, so that its spin shows.
Mesh ball_mesh(int slices, int stacks) {
  Mesh m = sphere_mesh(Eigen::Vector3d::Zero(), 1.0, slices, stacks);
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Eigen::Vector3d> patches;
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      patches.push_back(Eigen::Vector3d(0, s1, s2 * phi).normalized());
      patches.push_back(Eigen::Vector3d(s1, s2 * phi, 0).normalized());
      patches.push_back(Eigen::Vector3d(s2 * phi, 0, s1).normalized());
    }
  const double cos_patch = std::cos(0.36);  // patch angular radius [rad]
  for (std::size_t t = 0; t < m.vertices() / 3; ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += Eigen::Vector3d(m.xyz[9 * t + 3 * k], m.xyz[9 * t + 3 * k + 1], m.xyz[9 * t + 3 * k + 2]);
    c.normalize();
    bool dark = false;
    for (const Eigen::Vector3d& p : patches) dark |= c.dot(p) > cos_patch;
    const Rgba col = dark ? palette::kBallDark : palette::kBallLight;
    for (int k = 0; k < 3; ++k) m.rgba.insert(m.rgba.end(), {col.r, col.g, col.b, col.a});
  }
  return m;
}

void draw_mesh(const Mesh& m, bool colours) {
  glVertexPointer(3, GL_FLOAT, 0, m.xyz.data());
  glNormalPointer(GL_FLOAT, 0, m.normal.data());
  const bool per_vertex = colours && !m.rgba.empty();
  if (per_vertex) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, m.rgba.data());
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.vertices()));
  if (per_vertex) glDisableClientState(GL_COLOR_ARRAY);
}

void colour(const Rgba& c) { glColor4f(c.r, c.g, c.b, c.a); }

void multiply(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
              const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
  Eigen::Affine3d t = Eigen::Translation3d(p) * q * Eigen::Scaling(scale);
  glMultMatrixd(t.matrix().data());
}

// Left-side bodies by name ("lUpperLeg"), or by foot side.
bool right_side(const BodyDef& b) {
  if (b.foot != FootSide::kNone) return b.foot == FootSide::kRight;
  return b.name.size() > 1 && b.name[0] == 'r' && std::isupper(static_cast<unsigned char>(b.name[1]));
}

}  // namespace

Mesh sphere_mesh(const Eigen::Vector3d& center, double radius, int slices, int stacks) {
  std::vector<Row> rows = hemisphere_rows(radius, 0.0, stacks / 2, false);
  const std::vector<Row> top = hemisphere_rows(radius, 0.0, stacks / 2, true);
  rows.insert(rows.end(), top.begin() + 1, top.end());
  return transformed(revolve(rows, slices), Eigen::Quaterniond::Identity(), center);
}

Mesh capsule_mesh(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int slices, int stacks) {
  const Eigen::Vector3d axis = to - from;
  const double half = 0.5 * axis.norm();
  std::vector<Row> rows = hemisphere_rows(radius, -half, stacks, false);
  const std::vector<Row> top = hemisphere_rows(radius, half, stacks, true);
  rows.insert(rows.end(), top.begin(), top.end());  // the pair of equator rows is the cylinder
  const Eigen::Quaterniond q = half > 1e-12 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis)
                                            : Eigen::Quaterniond::Identity();
  return transformed(revolve(rows, slices), q, 0.5 * (from + to));
}

Mesh box_mesh(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3d du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
      du[u] = h[u];
      dv[v] = h[v];
      if (sign < 0) std::swap(du, dv);  // keep counter-clockwise seen from outside
      const Eigen::Vector3d f = c + n.cwiseProduct(h);
      add_quad(m, f - du - dv, f + du - dv, f + du + dv, f - du + dv, n, n, n, n);
    }
  }
  return m;
}

Renderer::Renderer(const CharacterModel& model) : root_(model.root) {
  for (const BodyDef& b : model.bodies) {
    Mesh mesh;
    for (const Shape& s : b.shapes) {
      switch (s.type) {
        // Fewer triangles on small shapes: the software rasteriser pays per triangle.
        case Shape::Type::kSphere: {
          const int slices = std::clamp(static_cast<int>(180.0 * s.radius), 8, 20);
          append(mesh, sphere_mesh(s.center_B, s.radius, slices, std::max(4, slices * 3 / 5)));
          break;
        }
        case Shape::Type::kCapsule: append(mesh, capsule_mesh(s.from_B, s.to_B, s.radius, 14, 4)); break;
        case Shape::Type::kBox: append(mesh, box_mesh(s.center_B, s.half_extents)); break;
      }
    }
    body_meshes_.push_back(std::move(mesh));
    body_colours_.push_back(right_side(b) ? palette::kBipedRight : palette::kBipedLeft);
  }
  unit_sphere_ = sphere_mesh(Eigen::Vector3d::Zero(), 1.0, 20, 12);
  unit_box_ = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  unit_cylinder_ = revolve({{0, 0, 0, -1}, {1, 0, 0, -1}, {1, 0, 1, 0}, {1, 1, 1, 0}, {1, 1, 0, 1}, {0, 1, 0, 1}}, 16);
  unit_cone_ = revolve({{0, 0, 0, -1}, {1, 0, 0, -1}, {1, 0, 1, 1}, {0, 1, 1, 1}}, 16);
  ball_ = ball_mesh(36, 20);
}

void Renderer::draw(const Scene& scene, const ViewCamera& camera, int width, int height) const {
  glViewport(0, 0, width, height);
  glClearColor(palette::kSkyHorizon.r, palette::kSkyHorizon.g, palette::kSkyHorizon.b, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d proj = projection_matrix(camera, double(width) / height);
  glLoadMatrixd(proj.data());
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d view = view_matrix(camera);
  glLoadMatrixd(view.data());

  // Lights are placed after the view matrix, so their directions are in W.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  const float ambient[] = {kAmbient, kAmbient, kAmbient, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  const float zero[] = {0, 0, 0, 1};
  const float sun[] = {kSun, kSun, kSun, 1.0f};
  const float fill[] = {kFill, kFill, kFill, 1.0f};
  const float sun_dir[] = {float(kSunToward_W.x()), float(kSunToward_W.y()), float(kSunToward_W.z()), 0.0f};
  const float fill_dir[] = {-0.6f, 0.7f, 0.4f, 0.0f};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, sun);
  glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
  glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
  glLightfv(GL_LIGHT0, GL_POSITION, sun_dir);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, zero);
  glLightfv(GL_LIGHT1, GL_AMBIENT, zero);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  const float fog[] = {palette::kSkyHorizon.r, palette::kSkyHorizon.g, palette::kSkyHorizon.b, 1.0f};
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogfv(GL_FOG_COLOR, fog);
  glFogf(GL_FOG_START, 35.0f);
  glFogf(GL_FOG_END, float(kGroundHalf));

  draw_ground(scene, camera);
  draw_casters(scene);

  // Opaque things.
  draw_bodies(scene.bodies, true);
  if (scene.ball) draw_ball(*scene.ball, scene.ball_radius, true);
  colour(palette::kGoal);
  for (const StaticBox& b : scene.goal_boxes) {
    glPushMatrix();
    multiply(b.center_W, b.q_W, b.half_extents);
    draw_mesh(unit_box_, false);
    glPopMatrix();
  }
  for (const Solid& s : scene.solids) draw_solid(s);
  for (const Arrow& a : scene.arrows) draw_arrow(a);
  // Arrows run through the legs: show their hidden parts faintly too.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_GREATER);
  for (Arrow a : scene.arrows) {
    a.colour.a = 0.45f;
    draw_arrow(a);
  }
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  // The ghost last, translucent: depth first, then colour on its front
  // surface only, so its own overlaps do not darken it. Its root is the real
  // pelvis, already drawn. Pushed back a little in depth so that where it
  // coincides with the real body (a target reached) the real body shows.
  if (!scene.ghost.empty()) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 64.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_bodies(scene.ghost, false, true);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthFunc(GL_EQUAL);
    colour(palette::kGhost);
    draw_bodies(scene.ghost, false, true);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  glDisable(GL_FOG);
  glDisable(GL_LIGHTING);
  draw_sky();
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Renderer::draw_sky() const {
  // Last, at the far plane behind everything: the depth test then fills only
  // the pixels nothing else covered (a software rasteriser's fill is the cost).
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  colour(palette::kSkyHorizon);
  glVertex3f(-1, -1, 1);
  glVertex3f(1, -1, 1);
  colour(palette::kSkyTop);
  glVertex3f(1, 1, 1);
  glVertex3f(-1, 1, 1);
  glEnd();
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
}

void Renderer::draw_ground(const Scene& scene, const ViewCamera& camera) const {
  // Tiles around the camera target in the stripes' frame (u across the stripes).
  const Eigen::Vector2d u = scene.stripe_axis_W.normalized(), v(-u.y(), u.x());
  const Eigen::Vector2d rel = camera.target_W.head<2>() - scene.stripe_origin_W;
  const long u0 = std::lround(rel.dot(u) / kTile), v0 = std::lround(rel.dot(v) / (2.0 * kTile));
  const long n = static_cast<long>(kGroundHalf / kTile);
  // Tiles, not one quad per stripe: fixed-function fog is computed per vertex
  // from |eye z|, which is not linear across a polygon reaching behind the eye.
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  for (long i = u0 - n; i < u0 + n; ++i) {
    colour((i % 2 + 2) % 2 ? palette::kFieldLight : palette::kFieldDark);
    for (long j = v0 - n / 2; j < v0 + n / 2; ++j) {
      const Eigen::Vector2d a = scene.stripe_origin_W + (i * kTile) * u + (j * 2.0 * kTile) * v;
      const Eigen::Vector2d b = a + kTile * u, c = b + 2.0 * kTile * v, d = a + 2.0 * kTile * v;
      glVertex3d(a.x(), a.y(), 0.0);
      glVertex3d(b.x(), b.y(), 0.0);
      glVertex3d(c.x(), c.y(), 0.0);
      glVertex3d(d.x(), d.y(), 0.0);
    }
  }
  glEnd();
  // The lines, a little above and pulled forward in depth.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  colour(palette::kLine);
  glBegin(GL_QUADS);
  for (const LineSegment& l : scene.lines) {
    const Eigen::Vector2d d = (l.b_W - l.a_W).normalized();
    // Overlap the ends by half a width so polyline joints have no gaps.
    const Eigen::Vector2d side = kLineHalfWidth * Eigen::Vector2d(-d.y(), d.x()), ext = kLineHalfWidth * d;
    const Eigen::Vector2d a = l.a_W - ext, b = l.b_W + ext;
    glVertex3d(a.x() - side.x(), a.y() - side.y(), 0.003);
    glVertex3d(b.x() - side.x(), b.y() - side.y(), 0.003);
    glVertex3d(b.x() + side.x(), b.y() + side.y(), 0.003);
    glVertex3d(a.x() + side.x(), a.y() + side.y(), 0.003);
  }
  glEnd();
  for (const Spot& spot : scene.spots) {
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(spot.center_W.x(), spot.center_W.y(), 0.003);
    for (int i = 0; i <= 24; ++i) {
      const double a = 2.0 * M_PI * i / 24;
      glVertex3d(spot.center_W.x() + spot.radius * std::cos(a), spot.center_W.y() + spot.radius * std::sin(a), 0.003);
    }
    glEnd();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::draw_bodies(const std::vector<BodyPose>& poses, bool own_colours, bool skip_root) const {
  for (std::size_t b = 0; b < poses.size() && b < body_meshes_.size(); ++b) {
    if (skip_root && static_cast<int>(b) == root_) continue;
    if (own_colours) colour(body_colours_[b]);
    glPushMatrix();
    multiply(poses[b].p_WB, poses[b].q_WB);
    draw_mesh(body_meshes_[b], false);
    glPopMatrix();
  }
}

void Renderer::draw_ball(const BodyPose& pose, double radius, bool colours) const {
  glPushMatrix();
  multiply(pose.p_WB, pose.q_WB, Eigen::Vector3d::Constant(radius));
  draw_mesh(ball_, colours);
  glPopMatrix();
}

void Renderer::draw_casters(const Scene& scene) const {
  // Planar shadows: everything flattened onto the ground along the sun, dark
  // and translucent; the stencil lets each ground pixel darken once.
  Eigen::Matrix4d flatten = Eigen::Matrix4d::Identity();
  flatten(0, 2) = -kSunToward_W.x() / kSunToward_W.z();
  flatten(1, 2) = -kSunToward_W.y() / kSunToward_W.z();
  flatten(2, 2) = 0.0;
  flatten(2, 3) = 0.006;  // just above the lines
  glPushMatrix();
  glMultMatrixd(flatten.data());
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);  // flattening mirrors some triangles
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glColor4f(0.0f, 0.05f, 0.0f, palette::kShadowAlpha);
  draw_bodies(scene.bodies, false);
  if (scene.ball) draw_ball(*scene.ball, scene.ball_radius, false);
  for (const StaticBox& b : scene.goal_boxes) {
    glPushMatrix();
    multiply(b.center_W, b.q_W, b.half_extents);
    draw_mesh(unit_box_, false);
    glPopMatrix();
  }
  for (const Solid& s : scene.solids) draw_solid(s);
  glDisable(GL_STENCIL_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glPopMatrix();
}

void Renderer::draw_arrow(const Arrow& a) const {
  const Eigen::Vector3d d = a.to_W - a.from_W;
  const double length = d.norm();
  if (length < 1e-6) return;
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
  const double head = std::min(0.35 * length, 6.0 * a.radius);
  colour(a.colour);
  glPushMatrix();
  multiply(a.from_W, q, Eigen::Vector3d(a.radius, a.radius, length - head));
  draw_mesh(unit_cylinder_, false);
  glPopMatrix();
  glPushMatrix();
  multiply(a.from_W + (length - head) / length * d, q, Eigen::Vector3d(2.5 * a.radius, 2.5 * a.radius, head));
  draw_mesh(unit_cone_, false);
  glPopMatrix();
}

void Renderer::draw_solid(const Solid& s) const {
  glPushMatrix();
  if (s.kind == Solid::Kind::kBox) {
    multiply(s.p_W, s.q_W, s.half_extents);
  } else {
    multiply(s.p_W, s.q_W, Eigen::Vector3d::Constant(s.half_extents.x()));
  }
  // The shadow pass sets its own colour; keep it (the caller disabled lighting then).
  if (glIsEnabled(GL_LIGHTING)) colour(s.colour);
  draw_mesh(s.kind == Solid::Kind::kBox ? unit_box_ : unit_sphere_, false);
  glPopMatrix();
}

}  // namespace soccerbiped::viewer
