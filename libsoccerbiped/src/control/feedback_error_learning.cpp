#include "soccerbiped/control/feedback_error_learning.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/json_reader.hpp"
#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped {

FeedbackErrorLearner::FeedbackErrorLearner(int channels, int bins, double rate)
    : channels_(channels), bins_(bins), rate_(rate) {
  if (channels < 1) throw DataError("fel", "channels", fmt::format("must be >= 1, got {}", channels));
  if (bins < 20 || bins > 1000) throw DataError("fel", "bins", fmt::format("must be in [20, 1000], got {}", bins));
  if (!(rate > 0.0 && rate <= 1.0)) throw DataError("fel", "rate", fmt::format("must be in (0, 1], got {}", rate));
  table_.assign(static_cast<std::size_t>(channels) * bins, Eigen::Vector3d::Zero());
  sum_.assign(channels, Eigen::Vector3d::Zero());
  count_.assign(channels, 0);
  open_bin_.assign(channels, -1);
}

int FeedbackErrorLearner::bin_of(double phase) const {
  return std::clamp(static_cast<int>(std::floor(phase * bins_)), 0, bins_ - 1);
}

const Eigen::Vector3d& FeedbackErrorLearner::feedforward(int channel, double phase) const {
  return table_[static_cast<std::size_t>(channel) * bins_ + bin_of(phase)];
}

void FeedbackErrorLearner::commit(int c) {
  if (open_bin_[c] >= 0 && count_[c] > 0 && learning_) {
    Eigen::Vector3d& ff = table_[static_cast<std::size_t>(c) * bins_ + open_bin_[c]];
    const Eigen::Vector3d mean_fb = sum_[c] / count_[c];
    ff = (1.0 - rate_) * ff + rate_ * (ff + mean_fb);
    ++updates_;
  }
  sum_[c].setZero();
  count_[c] = 0;
  open_bin_[c] = -1;
}

void FeedbackErrorLearner::observe(int channel, double phase, const Eigen::Vector3d& tau_fb) {
  const int b = bin_of(phase);
  if (b != open_bin_[channel]) {
    commit(channel);
    open_bin_[channel] = b;
  }
  sum_[channel] += tau_fb;
  ++count_[channel];
}

void FeedbackErrorLearner::flush() {
  for (int c = 0; c < channels_; ++c) commit(c);
}

std::string FeedbackErrorLearner::to_json() const {
  nlohmann::json j;
  j["schema"] = "soccerbiped.fel/1";
  j["channels"] = channels_;
  j["bins"] = bins_;
  j["rate"] = rate_;
  nlohmann::json table = nlohmann::json::array();
  for (const Eigen::Vector3d& v : table_) table.push_back({v.x(), v.y(), v.z()});
  j["table"] = std::move(table);
  return j.dump();
}

void FeedbackErrorLearner::load_json(const std::string& text, const std::string& source) {
  const nlohmann::json doc = parse_json_text(text, source);
  detail::ReadLog log;
  const detail::JsonNode root(doc, "", source, &log);
  if (root.at("schema").string() != "soccerbiped.fel/1") root.at("schema").fail("expected 'soccerbiped.fel/1'");
  const int channels = root.at("channels").integer();
  const int bins = root.at("bins").integer();
  if (channels != channels_ || bins != bins_)
    root.fail(fmt::format("tables are {} channels × {} bins; this controller has {} × {}", channels, bins,
                          channels_, bins_));
  const detail::JsonNode table = root.at("table");
  table.array_size(static_cast<long>(table_.size()));
  for (std::size_t i = 0; i < table_.size(); ++i) table_[i] = table.at(i).vec3();
  // The learning rate is the controller's; the saved one is a record.
  if (root.has("rate")) root.at("rate").non_negative();
  log.reject_unread(doc, source);
  for (int c = 0; c < channels_; ++c) {
    sum_[c].setZero();
    count_[c] = 0;
    open_bin_[c] = -1;
  }
}

}  // namespace soccerbiped
