#include "soccerbiped/sim/trace_writer.hpp"

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"
#include "soccerbiped/model/heading.hpp"

namespace soccerbiped {

TraceWriter::TraceWriter(const std::string& path, const CharacterModel& model, const LegJoints& legs)
    : path_(path), out_(path), root_(model.root), legs_(legs) {
  if (!out_) throw DataError("--trace", path, "cannot open file for writing");
  out_ << "time,com_x,com_y,com_z,vcom_x,vcom_y,vcom_z,heading,heading_ref,stance,phase,pelvis_z,"
          "grf_left_z,grf_right_z,ball_x,ball_y,ball_z,task,lankle_x,lankle_y,lankle_z,rankle_x,rankle_y,rankle_z,"
          "along,cross,on_line\n";
}

void TraceWriter::write(double now, const CharacterState& state, const GaitStatus& gait, const BallState* ball,
                        const SoccerTask* task) {
  out_ << fmt::format("{:.4f},{:.5f},{:.5f},{:.5f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.1f},{:.1f},",
                      now, state.p_WCom.x(), state.p_WCom.y(), state.p_WCom.z(), state.v_WCom.x(), state.v_WCom.y(),
                      state.v_WCom.z(), heading_of(state.bodies[root_].q_WB), gait.heading_reference,
                      gait.stance == Side::kLeft ? "L" : "R", gait.phase, state.bodies[root_].p_WB.z(),
                      state.foot_grf_W[0].z(), state.foot_grf_W[1].z());
  if (ball)
    out_ << fmt::format("{:.4f},{:.4f},{:.4f},", ball->p_WBl.x(), ball->p_WBl.y(), ball->p_WBl.z());
  else
    out_ << ",,,";
  out_ << (task ? to_string(task->phase()) : "walk");
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Eigen::Vector3d& a = state.joints[legs_.ankle_of(side)].anchor_W;
    out_ << fmt::format(",{:.4f},{:.4f},{:.4f}", a.x(), a.y(), a.z());
  }
  if (task)
    out_ << fmt::format(",{:.4f},{:.4f},{}", task->approach().along, task->approach().cross,
                        task->approach().on_line ? 1 : 0);
  else
    out_ << ",,,";
  out_ << "\n";
  if (!out_) throw DataError("--trace", path_, "could not write the trace (disk full?)");
}

void TraceWriter::flush() {
  out_.flush();
  if (!out_) throw DataError("--trace", path_, "could not write the trace (disk full?)");
}

}  // namespace soccerbiped
