// Logarithmic bins: edges at 10^(k/B) exactly, per-quantity counts, means and
// standard errors.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/observe/log_bins.hpp"

using namespace granref;

TEST_CASE("log bins put every tau in the bin whose edges enclose it", "[log_bins]") {
  LogBins b(10, {"a"});
  CHECK(b.bin_of(1.0) == 0);
  CHECK(b.bin_of(10.0) == 10);   // an edge belongs to the bin it opens
  CHECK(b.bin_of(9.999999) == 9);
  CHECK(b.bin_of(1e4) == 40);
  CHECK(b.bin_of(0.5) == -4);    // 10^-0.4 = 0.398 <= 0.5 < 10^-0.3 = 0.501
  for (double tau : {0.013, 1.7, 12.5, 999.0, 31622.0, 1e5}) {
    const int k = b.bin_of(tau);
    CHECK(b.lower_edge(k) <= tau);
    CHECK(tau < b.upper_edge(k));
  }
  CHECK_THROWS(b.bin_of(0.0));
  CHECK_THROWS(LogBins(0, {"a"}));
}

TEST_CASE("log bins keep count, mean and standard error per quantity", "[log_bins]") {
  LogBins b(5, {"x", "y"});
  for (double v : {1.0, 2.0, 3.0, 4.0}) b.add(2.0, 0, v);  // one bin
  b.add(2.1, 1, 7.0);
  b.add(200.0, 0, 5.0);
  const int k = b.bin_of(2.0);
  CHECK(b.bins() == std::vector<int>{k, b.bin_of(200.0)});
  const auto x = b.stat(k, 0), y = b.stat(k, 1);
  CHECK(x.n == 4);
  CHECK(x.mean == 2.5);
  // sample variance of 1..4 is 5/3; sem = sqrt(5/3 / 4)
  CHECK(x.sem == Approx(std::sqrt(5.0 / 12.0)).epsilon(1e-15));
  CHECK(y.n == 1);
  CHECK(y.mean == 7.0);
  CHECK(y.sem == 0.0);
  CHECK(b.stat(k + 1, 0).n == 0);
}
