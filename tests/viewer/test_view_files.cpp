// The viewer's camera math (shared by the renderer, mouse picking and the
// screenshot test) and its reader of --trace files.

#include <cstdio>
#include <fstream>

#include <catch2/catch.hpp>

#include "soccerbiped/model/data_error.hpp"
#include "trace_replay.hpp"
#include "view_camera.hpp"

using namespace soccerbiped;
using namespace soccerbiped::viewer;
using Catch::Matchers::Contains;

TEST_CASE("the camera projects its target to the image centre and picks ground points back") {
  ViewCamera c;
  c.eye_W = {1.6, -3.4, 1.3};
  c.target_W = {0.6, 0.0, 0.75};
  const auto centre = project_to_pixel(c, 640, 480, c.target_W);
  REQUIRE(centre);
  CHECK(centre->x() == Approx(320.0));
  CHECK(centre->y() == Approx(240.0));
  // Up in the world is up in the image (smaller row), and z is never flipped.
  const auto above = project_to_pixel(c, 640, 480, c.target_W + Eigen::Vector3d(0, 0, 0.5));
  REQUIRE(above);
  CHECK(above->y() < centre->y());
  // Points behind the eye have no pixel.
  CHECK_FALSE(project_to_pixel(c, 640, 480, c.eye_W - (c.target_W - c.eye_W)));
  // A ground point, projected, then picked through its pixel: the same point.
  for (const Eigen::Vector3d p : {Eigen::Vector3d(2.0, 1.0, 0.0), Eigen::Vector3d(-0.5, 0.3, 0.0)}) {
    const auto px = project_to_pixel(c, 640, 480, p);
    REQUIRE(px);
    const auto back = pixel_on_plane_W(c, 640, 480, px->x(), px->y(), 0.0);
    REQUIRE(back);
    CHECK((*back - p).norm() < 1e-9);
  }
  // The sky has no ground point.
  CHECK_FALSE(pixel_on_plane_W(c, 640, 480, 320.0, 0.0, 0.0));
}

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "viewer_" + name + ".csv";
  std::ofstream(path) << text;
  return path;
}
const std::string kHeader =
    "time,com_x,com_y,com_z,vcom_x,vcom_y,vcom_z,heading,heading_ref,stance,phase,pelvis_z,grf_left_z,grf_right_z,"
    "ball_x,ball_y,ball_z,task,lankle_x,lankle_y,lankle_z,rankle_x,rankle_y,rankle_z,along,cross,on_line\n";
}  // namespace

TEST_CASE("a trace reads back with and without a ball — bad traces name the file and line") {
  const std::string path = write_temp(
      "good", kHeader +
                  "0.0050,0.1,0.2,1.0,0,0,0,0.3,0.3,L,0.1,1.0,800.0,0.0,,,,walk,0.1,0.1,0.05,0.1,-0.1,0.05,,,\n"
                  "0.0100,0.2,0.2,1.0,0,0,0,0.3,0.3,L,0.1,1.0,790.0,5.0,1.5,0.0,0.11,approach,0.1,0.1,0.05,0.1,-0.1,0.05,1,2,0\n");
  const Trace t = read_trace(path);
  REQUIRE(t.samples.size() == 2);
  CHECK_FALSE(t.samples[0].p_WBall);
  REQUIRE(t.samples[1].p_WBall);
  CHECK(t.samples[1].p_WBall->x() == Approx(1.5));
  CHECK(t.samples[1].task == "approach");
  CHECK(t.samples[0].grf_z[0] == Approx(800.0));
  CHECK(t.samples[0].p_WAnkle[1].y() == Approx(-0.1));
  CHECK(&t.at(0.0) == &t.samples[0]);
  CHECK(&t.at(0.007) == &t.samples[0]);
  CHECK(&t.at(5.0) == &t.samples[1]);

  CHECK_THROWS_WITH(read_trace("/no/such/trace.csv"), Contains("--replay: /no/such/trace.csv: cannot open file for reading"));
  CHECK_THROWS_WITH(read_trace(write_temp("header", "time,com_x\n0,0\n")), Contains("line 1: no 'com_y' column"));
  CHECK_THROWS_WITH(read_trace(write_temp("empty", kHeader)), Contains("a header but no rows"));
  CHECK_THROWS_WITH(
      read_trace(write_temp("number", kHeader + "0.005,abc,0.2,1.0,0,0,0,0.3,0.3,L,0.1,1.0,800,0,,,,walk,0,0,0,0,0,0,,,\n")),
      Contains("line 2: column 'com_x': 'abc' is not a number"));
  CHECK_THROWS_WITH(read_trace(write_temp("short", kHeader + "0.005,0.1\n")), Contains("line 2: 2 fields, the header has 27"));
}
