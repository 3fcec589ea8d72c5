#pragma once
// Bitwise equality of doubles, for tests whose claim is "the same bits"
// (threads, skin, the cell grid), not "close".
#include <cstring>
#include <vector>

namespace granref::test {
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  // (an empty vector's data() may be null, which memcmp may not be given)
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace granref::test
