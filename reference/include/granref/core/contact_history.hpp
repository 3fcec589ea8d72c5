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
  // With a rolling sub-model (core/contact_model.hpp), the rolling
  // displacement psi of pair k at [3k, 3k + 3); empty without one.
  std::vector<double> roll;

  std::size_t size() const { return pair.size(); }
  bool empty() const { return pair.empty(); }
  void clear() { pair.clear(); xi.clear(); roll.clear(); }
  void push_back(std::uint64_t key, double x, double y, double z) {
    pair.push_back(key);
    xi.push_back(x); xi.push_back(y); xi.push_back(z);
  }
  void push_back(std::uint64_t key, const double x[3], const double r[3]) {
    push_back(key, x[0], x[1], x[2]);
    roll.push_back(r[0]); roll.push_back(r[1]); roll.push_back(r[2]);
  }
};

// Writes a history from its first entry, its final size known to be at most
// `capacity` (an engine's candidate count): plain stores instead of
// push_back's checks. What h held before is overwritten and cut off by
// finish(), so h need not be cleared first (growing it then zero-fills only
// what lies beyond its old size).
class HistoryWriter {
 public:
  HistoryWriter(ContactHistory& h, std::size_t capacity, bool rolling = false) : h_(h), rolling_(rolling) {
    h_.pair.resize(capacity);
    h_.xi.resize(3 * capacity);
    if (rolling_) h_.roll.resize(3 * capacity);
    else h_.roll.clear();
    key_ = h_.pair.data();
    xi_ = h_.xi.data();
    roll_ = rolling_ ? h_.roll.data() : nullptr;
  }
  void add(std::uint64_t key, const double xi[3]) {
    key_[n_] = key;
    xi_[3 * n_] = xi[0]; xi_[3 * n_ + 1] = xi[1]; xi_[3 * n_ + 2] = xi[2];
    ++n_;
  }
  void add(std::uint64_t key, const double xi[3], const double roll[3]) {
    roll_[3 * n_] = roll[0]; roll_[3 * n_ + 1] = roll[1]; roll_[3 * n_ + 2] = roll[2];
    add(key, xi);
  }
  // Cuts the history to what was added.
  void finish() {
    h_.pair.resize(n_);
    h_.xi.resize(3 * n_);
    if (rolling_) h_.roll.resize(3 * n_);
  }

 private:
  ContactHistory& h_;
  bool rolling_;
  std::uint64_t* key_;
  double* xi_;
  double* roll_;
  std::size_t n_ = 0;
};

// A pair's histories found by a HistoryCursor (nullptr: a new contact).
struct HistoryEntry {
  const double* xi = nullptr;
  const double* roll = nullptr;
};

// Forward-only lookup in a history, for a caller that visits pairs in
// ascending key order: the histories of `key`, or nullptrs for a new contact.
class HistoryCursor {
 public:
  explicit HistoryCursor(const ContactHistory& h)
      : key_(h.pair.data()), xi_(h.xi.data()), roll_(h.roll.empty() ? nullptr : h.roll.data()), n_(h.size()) {}
  const double* find(std::uint64_t key) { return find_entry(key).xi; }
  HistoryEntry find_entry(std::uint64_t key) {
    while (at_ < n_ && key_[at_] < key) ++at_;
    if (!(at_ < n_ && key_[at_] == key)) return {};
    return {xi_ + 3 * at_, roll_ ? roll_ + 3 * at_ : nullptr};
  }

 private:
  const std::uint64_t* key_;
  const double* xi_;
  const double* roll_;
  std::size_t n_, at_ = 0;
};

}  // namespace granref
