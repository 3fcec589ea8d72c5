#include "granref/observe/log_bins.hpp"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace granref {

LogBins::LogBins(int bins_per_decade, std::vector<std::string> quantities)
    : per_decade_(bins_per_decade), names_(std::move(quantities)) {
  if (per_decade_ < 1) throw std::invalid_argument("LogBins: bins per decade must be >= 1");
}

int LogBins::bin_of(double tau) const {
  if (!(tau > 0.0)) throw std::invalid_argument("LogBins: tau must be > 0");
  int b = int(std::floor(per_decade_ * std::log10(tau)));
  // log10 rounding at an exact edge: make the edges themselves decide.
  if (tau < lower_edge(b)) --b;
  else if (tau >= upper_edge(b)) ++b;
  return b;
}

double LogBins::lower_edge(int b) const { return std::pow(10.0, double(b) / per_decade_); }
double LogBins::upper_edge(int b) const { return std::pow(10.0, double(b + 1) / per_decade_); }

void LogBins::add(double tau, std::size_t q, double value) {
  auto& accs = bins_[bin_of(tau)];
  if (accs.empty()) accs.resize(names_.size());
  Acc& a = accs.at(q);
  ++a.n;
  const double d = value - a.mean;
  a.mean += d / double(a.n);
  a.m2 += d * (value - a.mean);
}

std::vector<int> LogBins::bins() const {
  std::vector<int> out;
  for (const auto& [b, accs] : bins_) out.push_back(b);
  return out;
}

LogBins::Stat LogBins::stat(int bin, std::size_t q) const {
  Stat s;
  const auto it = bins_.find(bin);
  if (it == bins_.end()) return s;
  const Acc& a = it->second.at(q);
  s.n = a.n;
  s.mean = a.mean;
  if (a.n >= 2) s.sem = std::sqrt(a.m2 / double(a.n - 1) / double(a.n));
  return s;
}

nlohmann::json LogBins::state() const {
  nlohmann::json bins = nlohmann::json::array();
  for (const auto& [b, accs] : bins_) {
    nlohmann::json row = nlohmann::json::array();
    for (const Acc& a : accs) row.push_back({a.n, a.mean, a.m2});
    bins.push_back({{"bin", b}, {"acc", row}});
  }
  return {{"per_decade", per_decade_}, {"quantities", names_}, {"bins", bins}};
}

void LogBins::restore(const nlohmann::json& j) {
  if (j.at("per_decade").get<int>() != per_decade_ || j.at("quantities").get<std::vector<std::string>>() != names_)
    throw std::invalid_argument("LogBins: the saved bins have other edges or quantities");
  bins_.clear();
  for (const auto& row : j.at("bins")) {
    auto& accs = bins_[row.at("bin").get<int>()];
    for (const auto& a : row.at("acc")) accs.push_back({a.at(0).get<long long>(), a.at(1).get<double>(), a.at(2).get<double>()});
    if (accs.size() != names_.size()) throw std::invalid_argument("LogBins: a saved bin has the wrong number of quantities");
  }
}

}  // namespace granref
