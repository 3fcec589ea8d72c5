#pragma once
// Logarithmic bins of a positive time tau: bin b holds tau in
// [10^(b/B), 10^((b+1)/B)) for B bins per decade, so runs that start at
// different tau (replicas at different Delta) share their bin edges and can
// be compared bin by bin. Each bin accumulates, per named quantity, the
// count, mean and standard error of the samples that fell in it (quantities
// may be sampled at different rates; each keeps its own count).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace granref {

class LogBins {
 public:
  LogBins(int bins_per_decade, std::vector<std::string> quantities);
  int bin_of(double tau) const;            // requires tau > 0
  double lower_edge(int bin) const;
  double upper_edge(int bin) const;
  void add(double tau, std::size_t quantity, double value);

  struct Stat {
    long long n = 0;
    double mean = 0.0;
    double sem = 0.0;  // standard error of the mean (0 for n < 2)
  };
  std::vector<int> bins() const;           // bins holding any sample, ascending
  Stat stat(int bin, std::size_t quantity) const;
  const std::vector<std::string>& quantities() const { return names_; }
  // Every accumulator, for a checkpoint: restore(state()) continues the same
  // sums bit for bit (doubles round-trip exactly through JSON's shortest form).
  nlohmann::json state() const;
  void restore(const nlohmann::json& state);  // throws std::invalid_argument on a mismatch

 private:
  struct Acc {
    long long n = 0;
    double mean = 0.0, m2 = 0.0;  // Welford: no cancellation for large n
  };
  int per_decade_;
  std::vector<std::string> names_;
  std::map<int, std::vector<Acc>> bins_;
};

}  // namespace granref
