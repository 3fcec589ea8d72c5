#pragma once
// The cell-list engine: particles binned in cells of side >= d + skin, a
// Verlet list of candidate pairs closer than d + skin (cells periodic in x
// and y, and in z when the box is), rebuilt when the
// largest displacement since the last build exceeds skin/2 (then no pair can
// have come into contact unseen: each moved < skin/2). The list may hold more
// candidates than contacts, never fewer. Each candidate stores the periodic
// shift found at build time, so the force loop needs no rounding. Pairs are
// kept sorted by (i, j): forces do not depend on when the list was built, nor
// on the skin (tests/unit/test_threads.cpp), which is tuned for speed alone.
//
// Threads (EngineConfig::threads > 1): the pair forces are computed in
// parallel into a per-pair buffer, then every particle sums its own pairs'
// forces in ascending pair order (an incidence list built with the pairs):
// the same additions in the same order as the serial loop, so the forces and
// the totals are bitwise those of one thread, for any number of threads.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "granref/engine/engine.hpp"

namespace granref {
namespace detail {
struct PairData;  // what the force loops read (cell_list_engine.cpp)
// The threaded path's per-pair results: each candidate's law result (an
// array of the law's Result, stored as raw aligned words), its overlap and
// its state (0: not in contact, 1: in contact, 2: in contact at r = 0, no force).
struct PairBuffers {
  std::vector<std::max_align_t> result;
  std::vector<double> delta;
  std::vector<std::uint8_t> state;
};
}  // namespace detail

// The frictional force loop's law step is built for AVX2 and for baseline
// x86-64 and runs the AVX2 build where the CPU has it; both give the same
// bits. For tests that compare the two: which one runs, and a switch
// (set_law_loop_avx2(true) throws where the CPU has no AVX2).
bool law_loop_avx2();
void set_law_loop_avx2(bool on);

// How fine the cell grid may be: by_particles (the engine's rule) caps it at
// 8 n + 27 cells for n particles, so that a sparse scene's rebuild costs O(n);
// none keeps cells as close to r_list as the box allows (tests compare the two).
enum class CellCap { by_particles, none };

class CellListEngine final : public Engine {
 public:
  explicit CellListEngine(const EngineConfig& config, CellCap cap = CellCap::by_particles);
  static constexpr const char* kind = "cell_list";  // make_engine() key
  const char* name() const override { return kind; }
  using Engine::compute_forces;
  ForceSummary compute_forces(Particles& p, const ContactHistory& history, ContactHistory& next,
                              double dt_history) override;
  std::vector<std::pair<int, int>> contact_pairs(const Particles& p) override;

  std::size_t n_candidates() const { return pair_i_.size(); }
  long long n_builds() const { return n_builds_; }
  // Cells along x, y, z of the last build.
  std::array<int, 3> grid() const { return grid_; }
  // The grid for n particles in box with cells at least r_list wide; open in
  // z, zspan is the particles' extent (with a periodic z, Lz).
  static std::array<int, 3> cell_grid(const Box& box, double r_list, double zspan, std::size_t n, CellCap cap);
  // Forces the next evaluation to rebuild (after positions jump, e.g. a restart).
  void invalidate() { valid_ = false; }

 private:
  bool needs_rebuild(const Particles& p) const;
  void rebuild(const Particles& p);
  void build_incidence(std::size_t n);
  ForceSummary compute_forces_threaded(Particles& p, const ContactHistory& history, ContactHistory& next, double dt);
  detail::PairData pair_data(const Particles& p) const;

  Box box_;
  contact::ContactModel model_;
  double skin_;
  double r_list_;  // d + skin
  CellCap cell_cap_;
  bool valid_ = false;
  long long n_builds_ = 0;
  // candidate pairs (structure of arrays)
  std::vector<std::int32_t> pair_i_, pair_j_;
  std::vector<double> shift_x_, shift_y_, shift_z_, pair_eta_, pair_m_eff_;
  // positions at the last build
  std::vector<double> x0_, y0_, z0_;
  // cell binning scratch (kept to avoid allocation)
  std::vector<std::int32_t> cell_of_, cell_start_, cell_fill_, cell_particles_;
  std::array<int, 3> grid_{0, 0, 0};                 // cells along x, y, z of the neighbour table
  bool grid_periodic_z_ = false;                      // and whether it wraps in z
  std::vector<std::int32_t> cell_nbr_, cell_nbr_count_;
  struct RowCandidate { std::int32_t j; double sx, sy, sz; };
  std::vector<RowCandidate> row_scratch_;
  // threaded path: incidence (pairs of each particle, ascending, with the sign of the pair's force on it)
  // and per-pair results (zeros for a pair out of contact)
  int threads_ = 1;
  std::vector<std::int32_t> inc_start_, inc_pair_;
  std::vector<double> inc_sign_;
  detail::PairBuffers buffers_;
  std::vector<HistoryEntry> hist_of_pair_;  // with friction: each candidate's histories in the evaluated state
  // serial path: each particle's force (and with friction torque) sums as (x, y, z, 0) quadruples, added by one
  // 4-wide operation per contact; all zeros between evaluations
  std::vector<double> acc_force_, acc_torque_;
};

}  // namespace granref
