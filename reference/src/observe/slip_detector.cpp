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

}  // namespace granref
