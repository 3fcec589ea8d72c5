#pragma once
// Slip detection from the top plate's velocity (paper section III, docs/model.md
// "Protocol" 2): a slip starts when v_x rises above the threshold and ends,
// at t_s, when it falls below it again. Excursions shorter than min_duration
// are noise and are dropped. Size S is the plate displacement from start to
// end; the spring force k_m (X_end - X) before and after gives the stress drop.
#include <optional>

#include <nlohmann/json.hpp>
#include <vector>

namespace granref {

struct Slip {
  int index = 0;           // 0-based, in order of ending
  double t_start = 0.0;
  double t_s = 0.0;        // end of the slip: onset of the stick phase
  double duration = 0.0;
  double S = 0.0;          // plate displacement during the slip
  double F_before = 0.0;   // drive-spring force at the start
  double F_after = 0.0;    // ... and at the end
  double stress_drop = 0.0;// (F_before - F_after) / (Lx Ly)
};

class SlipDetector {
 public:
  SlipDetector(double threshold, double min_duration, double area)
      : threshold_(threshold), min_duration_(min_duration), area_(area) {}
  // Feeds one sample; returns the slip if one just ended (and was long enough).
  std::optional<Slip> update(double t, double X, double VX, double F_spring);
  bool in_slip() const { return in_slip_; }
  // The slip under way, if any (for a run that ends during a slip).
  std::optional<Slip> ongoing(double t, double X, double F_spring) const;
  const std::vector<Slip>& slips() const { return slips_; }

  // The whole internal state, for checkpoints.
  struct State {
    bool in_slip = false;
    Slip current;
    double X_start = 0.0;
    std::vector<Slip> slips;
  };
  State state() const { return {in_slip_, current_, X_start_, slips_}; }
  void restore(const State& s) { in_slip_ = s.in_slip; current_ = s.current; X_start_ = s.X_start; slips_ = s.slips; }

 private:
  double threshold_, min_duration_, area_;
  bool in_slip_ = false;
  Slip current_;
  double X_start_ = 0.0;
  std::vector<Slip> slips_;
};

// JSON (checkpoints, metadata). Doubles round-trip exactly.
void to_json(nlohmann::json& j, const Slip& s);
void from_json(const nlohmann::json& j, Slip& s);
nlohmann::json state_to_json(const SlipDetector::State& s);
SlipDetector::State state_from_json(const nlohmann::json& j);

}  // namespace granref
