#pragma once
/// @file
/// Feedback error learning (FEL): feed-forward torques learned from the
/// feedback (PD) torques, per channel and phase bin.
///
/// Each channel (a joint role in a gait state, say) has `bins` entries over
/// phase [0, 1). While the phase stays in a bin the feedback torques are
/// averaged; when it leaves the bin, that bin's entry is updated once:
///   τ_ff ← (1 − α)·τ_ff + α·(τ_ff + τ̄_fb)  ( = τ_ff + α·τ̄_fb ).
/// Repeated cycles move the repeatable part of the torque into τ_ff, so the
/// PD gains can be lowered while tracking stays good. Like any iterative
/// learning without a forgetting filter it converges only where the PD loop is
/// fast compared with the motion (its complementary sensitivity keeps a phase
/// within ±90° over the harmonics the bins resolve); with a soft PD it drifts.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace soccerbiped {

class FeedbackErrorLearner {
 public:
  FeedbackErrorLearner() = default;
  /// Throws DataError unless 20 ≤ bins ≤ 1000, channels ≥ 1 and 0 < rate ≤ 1.
  FeedbackErrorLearner(int channels, int bins, double rate);

  int channels() const { return channels_; }
  int bins() const { return bins_; }
  double rate() const { return rate_; }
  bool learning() const { return learning_; }
  /// Freeze (false) or resume (true) the updates; feed-forward still applies.
  void set_learning(bool on) { learning_ = on; }

  /// The learned torque of `channel` at `phase` (clamped to [0, 1)).
  const Eigen::Vector3d& feedforward(int channel, double phase) const;
  /// Records a feedback torque at `phase`; updates a bin when the phase leaves it.
  void observe(int channel, double phase, const Eigen::Vector3d& tau_fb);
  /// Applies what was gathered in the current bin of every channel (at a state change).
  void flush();
  /// How many bin updates have been applied since construction.
  long updates() const { return updates_; }

  /// Tables as JSON (schema "soccerbiped.fel/1"), and back. `load_json`
  /// throws DataError naming `source` if the shape does not match.
  std::string to_json() const;
  void load_json(const std::string& text, const std::string& source);

 private:
  int bin_of(double phase) const;
  void commit(int channel);

  int channels_ = 0;
  int bins_ = 0;
  double rate_ = 0.1;
  bool learning_ = true;
  std::vector<Eigen::Vector3d> table_;   // channels × bins
  std::vector<Eigen::Vector3d> sum_;     // per channel: feedback gathered in the open bin
  std::vector<int> count_;               // per channel
  std::vector<int> open_bin_;            // per channel, -1 when none
  long updates_ = 0;
};

}  // namespace soccerbiped
