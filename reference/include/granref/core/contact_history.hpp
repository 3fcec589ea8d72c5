#pragma once
// The tangential contact history (docs/model.md "Friction"): for every pair
// in contact, the shear displacement xi of j relative to i, accumulated
// while the contact lasts and erased when it opens. It is part of the state,
// not of an engine: owned by System, keyed by the pair (i < j), kept in
// ascending key order (the canonical pair order both engines visit pairs in,
// so an engine reads it by one forward walk), written in checkpoints, and the
// same whichever engine or neighbour list produced it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace granref {

// The pair (i, j), i < j, as one ordered key.
constexpr std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) { return (std::uint64_t(i) << 32) | j; }

struct ContactHistory {
  std::vector<std::uint64_t> pair;  // pair_key(i, j), strictly ascending
  std::vector<double> xi;           // xi of pair k at [3k, 3k + 3)

  std::size_t size() const { return pair.size(); }
  bool empty() const { return pair.empty(); }
  void clear() { pair.clear(); xi.clear(); }
  void push_back(std::uint64_t key, double x, double y, double z) {
    pair.push_back(key);
    xi.push_back(x); xi.push_back(y); xi.push_back(z);
  }
};

// Appends to a history whose final size is known to be at most `capacity`
// (an engine's candidate count): plain stores instead of push_back's checks.
class HistoryWriter {
 public:
  HistoryWriter(ContactHistory& h, std::size_t capacity) : h_(h) {
    h_.pair.resize(capacity);
    h_.xi.resize(3 * capacity);
    key_ = h_.pair.data();
    xi_ = h_.xi.data();
  }
  void add(std::uint64_t key, const double xi[3]) {
    key_[n_] = key;
    xi_[3 * n_] = xi[0]; xi_[3 * n_ + 1] = xi[1]; xi_[3 * n_ + 2] = xi[2];
    ++n_;
  }
  // Cuts the history to what was added.
  void finish() {
    h_.pair.resize(n_);
    h_.xi.resize(3 * n_);
  }

 private:
  ContactHistory& h_;
  std::uint64_t* key_;
  double* xi_;
  std::size_t n_ = 0;
};

// Forward-only lookup in a history, for a caller that visits pairs in
// ascending key order: xi of `key`, or nullptr for a new contact.
class HistoryCursor {
 public:
  explicit HistoryCursor(const ContactHistory& h) : key_(h.pair.data()), xi_(h.xi.data()), n_(h.size()) {}
  const double* find(std::uint64_t key) {
    while (at_ < n_ && key_[at_] < key) ++at_;
    return at_ < n_ && key_[at_] == key ? xi_ + 3 * at_ : nullptr;
  }

 private:
  const std::uint64_t* key_;
  const double* xi_;
  std::size_t n_, at_ = 0;
};

}  // namespace granref
