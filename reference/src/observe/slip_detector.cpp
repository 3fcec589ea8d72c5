#include "granref/observe/slip_detector.hpp"

namespace granref {

std::optional<Slip> SlipDetector::update(double t, double X, double VX, double F_spring) {
  if (!in_slip_) {
    if (VX > threshold_) {
      in_slip_ = true;
      current_ = Slip{};
      current_.t_start = t;
      current_.F_before = F_spring;
      X_start_ = X;
    }
    return std::nullopt;
  }
  if (VX >= threshold_) return std::nullopt;
  in_slip_ = false;
  if (t - current_.t_start < min_duration_) return std::nullopt;  // noise
  Slip s = current_;
  s.index = int(slips_.size());
  s.t_s = t;
  s.duration = t - s.t_start;
  s.S = X - X_start_;
  s.F_after = F_spring;
  s.stress_drop = (s.F_before - s.F_after) / area_;
  slips_.push_back(s);
  return s;
}

std::optional<Slip> SlipDetector::ongoing(double t, double X, double F_spring) const {
  if (!in_slip_) return std::nullopt;
  Slip s = current_;
  s.index = int(slips_.size());
  s.t_s = t;  // not ended: t_s is the last time seen
  s.duration = t - s.t_start;
  s.S = X - X_start_;
  s.F_after = F_spring;
  s.stress_drop = (s.F_before - s.F_after) / area_;
  return s;
}

void to_json(nlohmann::json& j, const Slip& s) {
  j = {{"index", s.index}, {"t_start", s.t_start}, {"t_s", s.t_s}, {"duration", s.duration}, {"S", s.S},
       {"F_before", s.F_before}, {"F_after", s.F_after}, {"stress_drop", s.stress_drop}};
}

void from_json(const nlohmann::json& j, Slip& s) {
  s.index = j.at("index"); s.t_start = j.at("t_start"); s.t_s = j.at("t_s"); s.duration = j.at("duration");
  s.S = j.at("S"); s.F_before = j.at("F_before"); s.F_after = j.at("F_after"); s.stress_drop = j.at("stress_drop");
}

nlohmann::json state_to_json(const SlipDetector::State& s) {
  return {{"in_slip", s.in_slip}, {"current", s.current}, {"X_start", s.X_start}, {"slips", s.slips}};
}

SlipDetector::State state_from_json(const nlohmann::json& j) {
  SlipDetector::State s;
  s.in_slip = j.at("in_slip");
  s.current = j.at("current").get<Slip>();
  s.X_start = j.at("X_start");
  s.slips = j.at("slips").get<std::vector<Slip>>();
  return s;
}

}  // namespace granref
