#include "granref/engine/cell_list_engine.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "granref/contact/contact_law.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace granref {
namespace {
// std::round (half away from zero) without a library call: x86-64's baseline
// instruction set has no rounding instruction, and this runs for every pair
// the list build examines. Equal to std::round bit for bit (the sign of a zero
// result included) for |v| < 2^52; beyond, std::round itself.
inline double round_half_away(double v) {
  if (!(std::abs(v) < 4503599627370496.0)) return std::round(v);
  const double t = double(static_cast<long long>(v));  // toward zero, exact
  const double f = v - t;                               // exact
  const double r = f >= 0.5 ? t + 1.0 : (f <= -0.5 ? t - 1.0 : t);
  return std::copysign(r, v);
}
}  // namespace

CellListEngine::CellListEngine(const EngineConfig& config, CellCap cap)
    : box_(config.box), model_(config.model), skin_(config.skin), r_list_(config.model.d + config.skin),
      cell_cap_(cap), threads_(config.threads) {
  if (!(skin_ > 0.0)) throw std::invalid_argument("cell_list engine: skin must be > 0");
  if (threads_ < 1) throw std::invalid_argument("cell_list engine: threads must be >= 1");
  // One periodic image per pair within r_list: needs L > 2 r_list.
  if (box_.Lx <= 2.0 * r_list_ || box_.Ly <= 2.0 * r_list_ || (box_.periodic_z() && box_.Lz <= 2.0 * r_list_))
    throw std::invalid_argument(std::string("cell_list engine: Lx, Ly") + (box_.periodic_z() ? " and Lz" : " and") +
                                " must exceed 2 (d + skin) = " + std::to_string(2.0 * r_list_));
}

std::array<int, 3> CellListEngine::cell_grid(const Box& box, double r_list, double zspan, std::size_t n,
                                             CellCap cap) {
  const bool pz = box.periodic_z();
  // Open in z the particles' extent sets the cells; 4 n + 1 bounds them when
  // the extent is huge (a grain far away) whatever the cap.
  const int ncz_max = pz ? (1 << 20) : int(std::min<std::size_t>(4 * n + 1, 1u << 20));
  std::array<int, 3> nc{std::max(1, int(std::floor(box.Lx / r_list))), std::max(1, int(std::floor(box.Ly / r_list))),
                        std::max(1, std::min(ncz_max, int(std::floor(zspan / r_list))))};
  if (cap == CellCap::none) return nc;
  // Coarser cells are as correct as fine ones (any cell at least r_list wide
  // holds every partner of its particles in its 27 neighbours) and the pair
  // list is sorted into canonical order whatever the cells, so the cap changes
  // no force, only what a rebuild costs: with at most 8 n + 27 cells the cell
  // table and the neighbour table are O(n), like the particle loop. Without
  // it a sparse scene (two grains in a 40 x 40 box) rebuilt ~700 cells per
  // particle. Halving the axis with the most cells keeps the cells near cubic.
  const std::size_t max_cells = 8 * n + 27;
  while (std::size_t(nc[0]) * std::size_t(nc[1]) * std::size_t(nc[2]) > max_cells) {
    const auto axis = std::size_t(std::max_element(nc.begin(), nc.end()) - nc.begin());  // ties: x, then y
    nc[axis] = std::max(1, nc[axis] / 2);
  }
  return nc;
}

bool CellListEngine::needs_rebuild(const Particles& p) const {
  if (!valid_ || x0_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
    if (dx * dx + dy * dy + dz * dz > limit2) return true;
  }
  return false;
}

void CellListEngine::rebuild(const Particles& p) {
  const std::size_t n = p.size();
  x0_ = p.x; y0_ = p.y; z0_ = p.z;
  pair_i_.clear(); pair_j_.clear(); shift_x_.clear(); shift_y_.clear(); shift_z_.clear();
  pair_eta_.clear(); pair_m_eff_.clear();
  if (n == 0) { valid_ = true; ++n_builds_; return; }

  // Cells: at least r_list wide, periodic in x and y; in z periodic when the
  // box is, else spanning the particles' extent.
  const bool pz = box_.periodic_z();
  const auto [zlo_it, zhi_it] = std::minmax_element(p.z.begin(), p.z.end());
  const double zlo = pz ? 0.0 : *zlo_it, zspan = pz ? box_.Lz : *zhi_it - zlo;
  if (!std::isfinite(*zhi_it - *zlo_it)) throw std::runtime_error("cell_list engine: non-finite particle position");
  const std::array<int, 3> grid = cell_grid(box_, r_list_, zspan, n, cell_cap_);
  const int ncx = grid[0], ncy = grid[1], ncz = grid[2];  // named: a lambda below captures them
  const double cx = box_.Lx / ncx, cy = box_.Ly / ncy, cz = pz ? box_.Lz / ncz : std::max(r_list_, zspan / ncz);

  auto cell_of = [&](std::size_t i) {
    // cells from the box's lower corner (open in z: from the lowest particle)
    const double xw = box_.wrap(p.x[i], 0) - box_.xlo, yw = box_.wrap(p.y[i], 1) - box_.ylo;
    const double zw = pz ? box_.wrap(p.z[i], 2) - box_.zlo : p.z[i] - zlo;
    const int ix = std::min(ncx - 1, int(xw / cx));
    const int iy = std::min(ncy - 1, int(yw / cy));
    const int iz = std::min(ncz - 1, int(zw / cz));
    return (iz * ncy + iy) * ncx + ix;
  };
  // Binning by a counting sort: each cell's particles contiguous and ascending.
  const std::size_t n_cells = std::size_t(ncx) * ncy * ncz;
  cell_of_.resize(n);
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = cell_of(i);
    ++cell_start_[std::size_t(cell_of_[i]) + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  cell_particles_.resize(n);
  for (std::size_t i = 0; i < n; ++i) cell_particles_[std::size_t(cell_fill_[std::size_t(cell_of_[i])]++)] = std::int32_t(i);
  // Each cell's neighbour cells (kept while the grid stays the same),
  // de-duplicated: with fewer than 3 cells along a periodic axis two offsets
  // wrap onto the same cell.
  if (grid_ != grid || grid_periodic_z_ != pz) {
    grid_ = grid;
    grid_periodic_z_ = pz;
    cell_nbr_.resize(27 * n_cells);
    cell_nbr_count_.resize(n_cells);
    for (int iz = 0; iz < ncz; ++iz)
      for (int iy = 0; iy < ncy; ++iy)
        for (int ix = 0; ix < ncx; ++ix) {
          const std::size_t c = std::size_t((iz * ncy + iy) * ncx + ix);
          std::int32_t* nb = &cell_nbr_[27 * c];
          int nn = 0;
          for (int oz = -1; oz <= 1; ++oz) {
            const int jz = pz ? (iz + oz + ncz) % ncz : iz + oz;
            if (jz < 0 || jz >= ncz) continue;
            for (int oy = -1; oy <= 1; ++oy)
              for (int ox = -1; ox <= 1; ++ox) {
                const int jx = (ix + ox + ncx) % ncx, jy = (iy + oy + ncy) % ncy;
                nb[nn++] = (jz * ncy + jy) * ncx + jx;
              }
          }
          std::sort(nb, nb + nn);
          cell_nbr_count_[c] = std::int32_t(std::unique(nb, nb + nn) - nb);
        }
  }

  // Rows in index order: particle a's partners b > a within r_list, sorted by
  // b, so the list comes out in canonical (i, j) order without a global sort.
  // Canonical order is what makes the forces a pure function of the state:
  // the force sums add the same terms in the same order whichever superset of
  // the contacts the list holds (pairs out of contact are skipped, not added
  // as zeros), so they do not depend on when the list was built or on the
  // skin, and a resumed run is bitwise the uninterrupted one.
  const double r2_list = r_list_ * r_list_;
  const double inv_Lx = 1.0 / box_.Lx, inv_Ly = 1.0 / box_.Ly, inv_Lz = pz ? 1.0 / box_.Lz : 0.0;
  std::vector<RowCandidate>& row = row_scratch_;
  for (std::size_t ua = 0; ua < n; ++ua) {
    const int a = int(ua);
    const std::size_t c = std::size_t(cell_of_[ua]);
    row.clear();
    for (int k = 0; k < cell_nbr_count_[c]; ++k) {
      const std::size_t nc = std::size_t(cell_nbr_[27 * c + std::size_t(k)]);
      for (std::int32_t m = cell_start_[nc]; m < cell_start_[nc + 1]; ++m) {
        const int b = cell_particles_[std::size_t(m)];
        if (b <= a || !model_.interacts_of(p.body[a], p.body[b])) continue;
        // The nearest image: for a pair within r_list < L/2, raw * (1/L) and
        // raw / L round to the same integer, the one std::round would give.
        // Open in z the shift is +0, and raw_z + 0 is raw_z bit for bit.
        const double raw_z = p.z[b] - p.z[a];
        const double sz = pz ? -box_.Lz * round_half_away(raw_z * inv_Lz) : 0.0;
        const double dz = raw_z + sz;
        if (dz * dz >= r2_list) continue;
        const double raw_x = p.x[b] - p.x[a], raw_y = p.y[b] - p.y[a];
        const double sx = -box_.Lx * round_half_away(raw_x * inv_Lx);
        const double sy = -box_.Ly * round_half_away(raw_y * inv_Ly);
        const double dx = raw_x + sx, dy = raw_y + sy;
        if (dx * dx + dy * dy + dz * dz >= r2_list) continue;
        row.push_back({b, sx, sy, sz});
      }
    }
    // Insertion sort by j: rows hold a handful of candidates.
    for (std::size_t u = 1; u < row.size(); ++u)
      for (std::size_t v = u; v > 0 && row[v - 1].j > row[v].j; --v) std::swap(row[v - 1], row[v]);
    for (const auto& cand : row) {
      pair_i_.push_back(a); pair_j_.push_back(cand.j);
      shift_x_.push_back(cand.sx); shift_y_.push_back(cand.sy); shift_z_.push_back(cand.sz);
      pair_eta_.push_back(model_.eta_of(p.body[a], p.body[std::size_t(cand.j)]));
      pair_m_eff_.push_back(model_.m_eff_of(p.body[a], p.body[std::size_t(cand.j)]));
    }
  }
  if (threads_ > 1) build_incidence(n);
  valid_ = true;
  ++n_builds_;
}

void CellListEngine::build_incidence(std::size_t n) {
  const std::size_t np = pair_i_.size();
  inc_start_.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k) { ++inc_start_[std::size_t(pair_i_[k]) + 1]; ++inc_start_[std::size_t(pair_j_[k]) + 1]; }
  for (std::size_t i = 0; i < n; ++i) inc_start_[i + 1] += inc_start_[i];
  inc_pair_.resize(2 * np);
  inc_sign_.resize(2 * np);
  std::vector<std::int32_t> fill(inc_start_.begin(), inc_start_.end() - 1);
  for (std::size_t k = 0; k < np; ++k) {  // ascending k: each particle's list comes out ascending
    const std::size_t a = std::size_t(fill[std::size_t(pair_i_[k])]++), b = std::size_t(fill[std::size_t(pair_j_[k])]++);
    inc_pair_[a] = std::int32_t(k); inc_sign_[a] = -1.0;  // the pair's i: fx[i] -= g
    inc_pair_[b] = std::int32_t(k); inc_sign_[b] = 1.0;   // the pair's j: fx[j] += g
  }
}

namespace detail {
// What the force loops read: the particle arrays, the candidate pairs and the
// contact constants, copied into locals once per evaluation (nothing is
// reloaded per pair).
struct PairData {
  const double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;
  const std::int32_t *i, *j;
  const double *shift_x, *shift_y, *shift_z, *eta, *m_eff;
  double d2;
  std::size_t n;
};
}  // namespace detail

namespace {
using detail::PairData;

// Candidate k = (i, j)'s separation (x_j - x_i with the stored periodic
// shift; +0 in z when z is open, which changes no bit) and r^2.
struct Separation {
  int i, j;
  double dx, dy, dz, r2;
};
// (Forced inline: with eight Law instantiations calling it, GCC 12 stopped
// inlining it, and the call with its 40-byte result through memory made the
// frictionless step 1.23x slower; docs/performance.md "Where the step's
// instructions go".)
inline __attribute__((always_inline)) Separation separation(const PairData& a, std::size_t k) {
  const int i = a.i[k], j = a.j[k];
  const double dx = a.x[j] - a.x[i] + a.shift_x[k];
  const double dy = a.y[j] - a.y[i] + a.shift_y[k];
  const double dz = a.z[j] - a.z[i] + a.shift_z[k];
  return {i, j, dx, dy, dz, dx * dx + dy * dy + dz * dz};
}

// The contact law of a pair at r > 0 from its separation (dx, dy, dz; r),
// relative velocity dv = v_j - v_i and, with friction, its spins and
// histories: the arithmetic every force loop shares (the same in all is what
// makes them bitwise equal).
template <class L>
inline contact::PairForce contact_force(const contact::ContactModel& law, double dx, double dy, double dz, double r,
                                        const double dv[3], double eta, double m_eff, const double* w_i,
                                        const double* w_j, const double* xi_old, const double* roll_old, double dt) {
  const double inv_r = 1.0 / r;
  contact::PairKinematics kin;
  kin.n[0] = dx * inv_r; kin.n[1] = dy * inv_r; kin.n[2] = dz * inv_r;
  kin.delta = law.d - r;
  kin.dv[0] = dv[0]; kin.dv[1] = dv[1]; kin.dv[2] = dv[2];
  kin.v_n = kin.dv[0] * kin.n[0] + kin.dv[1] * kin.n[1] + kin.dv[2] * kin.n[2];
  if constexpr (L::friction) return contact::pair_force<L>(law, kin, eta, m_eff, w_i, w_j, xi_old, roll_old, dt);
  return contact::pair_force<L>(law, kin, eta, 0.0, nullptr, nullptr, nullptr, nullptr, 0.0);
}

// The terms of a candidate in contact (r^2 < d^2), for the frictionless
// serial loop and the threaded one: delta = d - r and the contact law's
// result for the pair's geometry. At r == 0 the normal is undefined: the pair
// counts as a contact with no force (c is zero, normal = false) and keeps no
// history.
struct ContactTerm {
  double delta;
  bool normal;
  contact::PairForce c;
};
template <class L>
inline ContactTerm contact_term(const PairData& a, const contact::ContactModel& law, std::size_t k, const Separation& s,
                                const HistoryEntry& old, double dt) {
  const double r = std::sqrt(s.r2);
  ContactTerm t;
  t.delta = law.d - r;
  t.normal = r != 0.0;
  if (!t.normal) {
    t.c = contact::zero_pair_force();
    return t;
  }
  const int i = s.i, j = s.j;
  const double dv[3] = {a.vx[j] - a.vx[i], a.vy[j] - a.vy[i], a.vz[j] - a.vz[i]};
  if constexpr (L::friction) {
    const double w_i[3] = {a.wx[i], a.wy[i], a.wz[i]}, w_j[3] = {a.wx[j], a.wy[j], a.wz[j]};
    t.c = contact_force<L>(law, s.dx, s.dy, s.dz, r, dv, a.eta[k], a.m_eff[k], w_i, w_j, old.xi, old.roll, dt);
  } else {
    (void)old;
    t.c = contact_force<L>(law, s.dx, s.dy, s.dz, r, dv, a.eta[k], 0.0, nullptr, nullptr, nullptr, nullptr, 0.0);
  }
  return t;
}

std::uint64_t key_of(const Separation& s) { return pair_key(std::uint32_t(s.i), std::uint32_t(s.j)); }

// The serial loop with friction, in blocks of candidates: (1) the block's
// contacts at r > 0 gathered, in pair order, into arrays (their separation,
// relative velocity, spins and histories; a contact at r == 0 only counted: it
// adds zeros and keeps no history); (2) the law over the
// gathered contacts, one independent evaluation each, a loop the compiler
// vectorises (contact_force's Coulomb step has no branch); (3) each result
// added in pair order: forces and torques into the particles' (x, y, z, 0)
// quadruples F and T (scatter_block; copied into p by unpack_sums at the
// end), then the energies, counts and new histories (ascending keys).
// Per contact the same operations on the same numbers, in pair order, as a
// loop that evaluates and adds one contact at a time (the threaded path's
// pass 1 and 2): bitwise the same result (tests/unit/test_threads.cpp).
constexpr std::size_t kBlock = 64;
struct FrictionBlock {
  std::int32_t i[kBlock], j[kBlock];
  double dx[kBlock], dy[kBlock], dz[kBlock], r2[kBlock], eta[kBlock], m_eff[kBlock];
  double dv[3][kBlock], w_i[3][kBlock], w_j[3][kBlock], xi0[3][kBlock];
  double f[3][kBlock], torque[3][kBlock], xi[3][kBlock];
  double delta[kBlock], U_n[kBlock], P_n[kBlock], U_t[kBlock], P_t[kBlock], E_slide[kBlock];
  double sliding[kBlock], near_limit[kBlock];  // 1.0 or 0.0: doubles, so that the vectorised loop can store them
};
// Step (1)'s walk of both serial loops: from candidate k on, each contact
// counted, and each at r > 0 handed to gather(s, k, m) as the block's m-th,
// until the block is full or the list ends (k is left at the next candidate).
// A contact at r == 0 only counts, with delta = d: it adds zeros (which change
// no bit, since the sums start at +0 and are never -0, and a + (+-0) == a for
// every other a) and keeps no history. Returns the number gathered.
template <class Gather>
inline __attribute__((always_inline)) std::size_t gather_block(const PairData& a, std::size_t& k, double d,
                                                              std::size_t& n_contacts, double& max_overlap,
                                                              Gather&& gather) {
  std::size_t m = 0;
  for (; k < a.n && m < kBlock; ++k) {
    const Separation s = separation(a, k);
    if (s.r2 >= a.d2) continue;
    ++n_contacts;
    if (s.r2 == 0.0) {
      max_overlap = std::max(max_overlap, d);
      continue;
    }
    gather(s, k, m);
    ++m;
  }
  return m;
}

// With a rolling sub-model, beside it: the rolling histories and results.
struct RollingBlock {
  double roll0[3][kBlock], roll[3][kBlock], torque_roll[3][kBlock];
  double U_r[kBlock], P_r[kBlock], E_slide_r[kBlock];
};
struct NoRollingBlock {};
template <class L>
using RollingBlockOf = std::conditional_t<L::rolling, RollingBlock, NoRollingBlock>;

// Step (2) of friction_force_loop: the law of each gathered contact, one
// independent evaluation per contact, a loop the compiler vectorises. Built
// twice, for AVX2 (4 contacts per instruction) and for baseline x86-64 (2,
// SSE2); the AVX2 build runs where the CPU has it (law_loop_avx2). The two are
// bitwise the same: each lane does the IEEE operations of the source (add,
// multiply, divide, sqrt: correctly rounded at any width) and nothing is fused
// (-ffp-contract=off; FMA is not among AVX2's instructions).
template <class L>
inline __attribute__((always_inline)) void law_of_block_impl(const contact::ContactModel& law_in, FrictionBlock& b,
                                                              RollingBlockOf<L>& rb, std::size_t m, double dt) {
  const contact::ContactModel law = law_in;  // a local copy: the stores into b cannot alias it
#pragma GCC ivdep
  for (std::size_t q = 0; q < m; ++q) {
    const double r = std::sqrt(b.r2[q]);
    const double dv[3] = {b.dv[0][q], b.dv[1][q], b.dv[2][q]};
    const double w_i[3] = {b.w_i[0][q], b.w_i[1][q], b.w_i[2][q]}, w_j[3] = {b.w_j[0][q], b.w_j[1][q], b.w_j[2][q]};
    const double xi0[3] = {b.xi0[0][q], b.xi0[1][q], b.xi0[2][q]};
    const double* roll0 = nullptr;
    double roll0_q[3];
    if constexpr (L::rolling) {
      for (int d = 0; d < 3; ++d) roll0_q[d] = rb.roll0[d][q];
      roll0 = roll0_q;
    } else {
      (void)rb; (void)roll0_q;
    }
    const contact::PairForce c =
        contact_force<L>(law, b.dx[q], b.dy[q], b.dz[q], r, dv, b.eta[q], b.m_eff[q], w_i, w_j, xi0, roll0, dt);
    b.delta[q] = law.d - r;
    for (int d = 0; d < 3; ++d) { b.f[d][q] = c.f[d]; b.torque[d][q] = c.torque[d]; b.xi[d][q] = c.xi[d]; }
    b.U_n[q] = c.U_n; b.P_n[q] = c.P_n; b.U_t[q] = c.U_t; b.P_t[q] = c.P_t; b.E_slide[q] = c.E_slide;
    b.sliding[q] = c.sliding ? 1.0 : 0.0;
    b.near_limit[q] = c.near_limit ? 1.0 : 0.0;
    if constexpr (L::rolling) {
      for (int d = 0; d < 3; ++d) { rb.roll[d][q] = c.roll[d]; rb.torque_roll[d][q] = c.torque_roll[d]; }
      rb.U_r[q] = c.U_r; rb.P_r[q] = c.P_r; rb.E_slide_r[q] = c.E_slide_r;
    }
  }
}
#if defined(__x86_64__)
template <class L>
__attribute__((target("avx2"))) void law_of_block_avx2(const contact::ContactModel& law, FrictionBlock& b,
                                                       RollingBlockOf<L>& rb, std::size_t m, double dt) {
  law_of_block_impl<L>(law, b, rb, m, dt);
}
bool cpu_has_avx2() {
  __builtin_cpu_init();  // it may run from a static initialiser, before libgcc's own
  return __builtin_cpu_supports("avx2");
}
#else
bool cpu_has_avx2() { return false; }
#endif
std::atomic<bool> g_law_loop_avx2{cpu_has_avx2()};
template <class L>
void law_of_block(const contact::ContactModel& law, FrictionBlock& b, RollingBlockOf<L>& rb, std::size_t m, double dt) {
#if defined(__x86_64__)
  if (g_law_loop_avx2.load(std::memory_order_relaxed)) return law_of_block_avx2<L>(law, b, rb, m, dt);
#endif
  law_of_block_impl<L>(law, b, rb, m, dt);  // baseline x86-64
}

// Contact q's particles' quadruples: the force sums of its i and j, the torque sums of its i and j.
struct Quads {
  double *Fi, *Fj, *Ti, *Tj;
};
inline __attribute__((always_inline)) Quads quads_of(const FrictionBlock& b, std::size_t q, double* F, double* T) {
  const std::size_t i = 4 * std::size_t(b.i[q]), j = 4 * std::size_t(b.j[q]);
  return {F + i, F + j, T + i, T + j};
}
// Step (3)'s forces and torques: each contact's added to its particles'
// (x, y, z, 0) quadruples in pair order, F_j += f, F_i -= f, T_i += t, T_j += t
// (and the rolling torque: T_i += t_r, T_j -= t_r), each component the same
// IEEE addition in the same order as on separate x, y, z arrays (the fourth
// lane adds zeros), so the sums are those bits; one 4-wide operation per
// quadruple with AVX2 (scatter_block_avx2), componentwise otherwise.
template <class L>
inline __attribute__((always_inline)) void scatter_block_impl(const FrictionBlock& b, const RollingBlockOf<L>& rb,
                                                               std::size_t m, double* F, double* T) {
  for (std::size_t q = 0; q < m; ++q) {
    const Quads at = quads_of(b, q, F, T);
    double *Fi = at.Fi, *Fj = at.Fj, *Ti = at.Ti, *Tj = at.Tj;
    for (int d = 0; d < 3; ++d) { Fj[d] += b.f[d][q]; Fi[d] -= b.f[d][q]; }
    for (int d = 0; d < 3; ++d) { Ti[d] += b.torque[d][q]; Tj[d] += b.torque[d][q]; }
    if constexpr (L::rolling)
      for (int d = 0; d < 3; ++d) { Ti[d] += rb.torque_roll[d][q]; Tj[d] -= rb.torque_roll[d][q]; }
    else
      (void)rb;
  }
}
#if defined(__x86_64__)
template <class L>
__attribute__((target("avx2"))) void scatter_block_avx2(const FrictionBlock& b, const RollingBlockOf<L>& rb,
                                                        std::size_t m, double* F, double* T) {
  for (std::size_t q = 0; q < m; ++q) {
    const Quads at = quads_of(b, q, F, T);
    double *Fi = at.Fi, *Fj = at.Fj, *Ti = at.Ti, *Tj = at.Tj;
    const __m256d f = _mm256_set_pd(0.0, b.f[2][q], b.f[1][q], b.f[0][q]);
    const __m256d t = _mm256_set_pd(0.0, b.torque[2][q], b.torque[1][q], b.torque[0][q]);
    _mm256_storeu_pd(Fj, _mm256_add_pd(_mm256_loadu_pd(Fj), f));
    _mm256_storeu_pd(Fi, _mm256_sub_pd(_mm256_loadu_pd(Fi), f));
    _mm256_storeu_pd(Ti, _mm256_add_pd(_mm256_loadu_pd(Ti), t));
    _mm256_storeu_pd(Tj, _mm256_add_pd(_mm256_loadu_pd(Tj), t));
    if constexpr (L::rolling) {
      const __m256d tr = _mm256_set_pd(0.0, rb.torque_roll[2][q], rb.torque_roll[1][q], rb.torque_roll[0][q]);
      _mm256_storeu_pd(Ti, _mm256_add_pd(_mm256_loadu_pd(Ti), tr));
      _mm256_storeu_pd(Tj, _mm256_sub_pd(_mm256_loadu_pd(Tj), tr));
    } else {
      (void)rb;
    }
  }
}
#endif
template <class L>
void scatter_block(const FrictionBlock& b, const RollingBlockOf<L>& rb, std::size_t m, double* F, double* T) {
#if defined(__x86_64__)
  if (g_law_loop_avx2.load(std::memory_order_relaxed)) return scatter_block_avx2<L>(b, rb, m, F, T);
#endif
  scatter_block_impl<L>(b, rb, m, F, T);
}

// The quadruples' sums into p's force and torque arrays, each quadruple
// zeroed behind (the next evaluation starts from zeros, as the arrays did).
void unpack_sums(Particles& p, double* F, double* T) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    double* Fi = F + 4 * i;
    double* Ti = T + 4 * i;
    p.fx[i] = Fi[0]; p.fy[i] = Fi[1]; p.fz[i] = Fi[2];
    p.tx[i] = Ti[0]; p.ty[i] = Ti[1]; p.tz[i] = Ti[2];
    Fi[0] = Fi[1] = Fi[2] = 0.0;
    Ti[0] = Ti[1] = Ti[2] = 0.0;
  }
}

template <class L>
ForceSummary friction_force_loop(Particles& p, const PairData& a, const contact::ContactModel& law_in,
                                 const ContactHistory& history, ContactHistory& next, double dt, double* F,
                                 double* T) {
  FrictionBlock b;  // ~17 KB on the stack: stays in L1
  RollingBlockOf<L> rb;
  const contact::ContactModel law = law_in;  // a local copy: the stores into F and T cannot alias it
  HistoryCursor cursor(history);
  HistoryWriter writer(next, a.n, L::rolling);
  double U = 0.0, P = 0.0, max_overlap = 0.0, U_t = 0.0, P_t = 0.0, E_slide = 0.0;
  double U_r = 0.0, P_r = 0.0, E_slide_r = 0.0;
  std::size_t n_contacts = 0, n_sliding = 0, n_near_limit = 0;
  for (std::size_t k = 0; k < a.n;) {
    const std::size_t m = gather_block(a, k, law.d, n_contacts, max_overlap, [&](const Separation& s, std::size_t cand,
                                                                                 std::size_t m) {  // (1)
      const int i = s.i, j = s.j;
      const HistoryEntry old = cursor.find_entry(key_of(s));
      b.i[m] = i; b.j[m] = j;
      b.dx[m] = s.dx; b.dy[m] = s.dy; b.dz[m] = s.dz; b.r2[m] = s.r2;
      b.dv[0][m] = a.vx[j] - a.vx[i]; b.dv[1][m] = a.vy[j] - a.vy[i]; b.dv[2][m] = a.vz[j] - a.vz[i];
      b.w_i[0][m] = a.wx[i]; b.w_i[1][m] = a.wy[i]; b.w_i[2][m] = a.wz[i];
      b.w_j[0][m] = a.wx[j]; b.w_j[1][m] = a.wy[j]; b.w_j[2][m] = a.wz[j];
      for (int q = 0; q < 3; ++q) b.xi0[q][m] = old.xi ? old.xi[q] : 0.0;  // 0.0 + v dt == v dt: a new contact
      if constexpr (L::rolling)
        for (int q = 0; q < 3; ++q) rb.roll0[q][m] = old.roll ? old.roll[q] : 0.0;
      b.eta[m] = a.eta[cand]; b.m_eff[m] = a.m_eff[cand];
    });
    law_of_block<L>(law, b, rb, m, dt);  // (2)
    scatter_block<L>(b, rb, m, F, T);      // (3)
    for (std::size_t q = 0; q < m; ++q) {
      const int i = b.i[q], j = b.j[q];
      max_overlap = std::max(max_overlap, b.delta[q]);
      U += b.U_n[q];
      P += b.P_n[q];
      U_t += b.U_t[q]; P_t += b.P_t[q]; E_slide += b.E_slide[q]; n_sliding += b.sliding[q] != 0.0;
      n_near_limit += b.near_limit[q] != 0.0;
      const double xi[3] = {b.xi[0][q], b.xi[1][q], b.xi[2][q]};
      if constexpr (L::rolling) {
        U_r += rb.U_r[q]; P_r += rb.P_r[q]; E_slide_r += rb.E_slide_r[q];
        const double roll[3] = {rb.roll[0][q], rb.roll[1][q], rb.roll[2][q]};
        writer.add(pair_key(std::uint32_t(i), std::uint32_t(j)), xi, roll);
      } else {
        writer.add(pair_key(std::uint32_t(i), std::uint32_t(j)), xi);
      }
    }
  }
  writer.finish();
  unpack_sums(p, F, T);
  ForceSummary sum;
  sum.U_elastic = U;
  sum.P_dissipation = P;
  sum.max_overlap = max_overlap;
  sum.n_contacts = n_contacts;
  sum.U_tangential = U_t; sum.P_tangential = P_t; sum.E_slide = E_slide; sum.n_sliding = n_sliding;
  sum.n_near_limit = n_near_limit;
  sum.U_rolling = U_r; sum.P_rolling = P_r; sum.E_slide_rolling = E_slide_r;
  return sum;
}

// The serial loop without friction, in blocks of candidates as the
// frictional one: (1) the block's contacts at r > 0 gathered in pair order
// (gather_block); (2) the normal law over them, one independent evaluation each, a loop the
// compiler vectorises (AVX2 where the CPU has it, bitwise the same as the
// baseline build, as law_of_block); (3) each force added in pair order into the
// particles' (x, y, z, 0) quadruples, F_j += f, F_i -= f (one 4-wide operation
// each with AVX2), and U, P and the largest overlap in pair order. Per contact
// the same operations on the same numbers in the same order as a loop that
// adds one contact at a time (the threaded path): bitwise the same.
struct NormalBlock {
  std::int32_t i[kBlock], j[kBlock];
  double dx[kBlock], dy[kBlock], dz[kBlock], r2[kBlock], eta[kBlock];
  double dv[3][kBlock];
  double f[3][kBlock], delta[kBlock], U_n[kBlock], P_n[kBlock];
};
template <class L>
inline __attribute__((always_inline)) void normal_law_of_block_impl(const contact::ContactModel& law_in,
                                                                     NormalBlock& b, std::size_t m) {
  static_assert(!L::friction, "the frictionless block");
  const contact::ContactModel law = law_in;  // a local copy: the stores into b cannot alias it
#pragma GCC ivdep
  for (std::size_t q = 0; q < m; ++q) {
    const double r = std::sqrt(b.r2[q]);
    const double dv[3] = {b.dv[0][q], b.dv[1][q], b.dv[2][q]};
    const contact::PairForce c =
        contact_force<L>(law, b.dx[q], b.dy[q], b.dz[q], r, dv, b.eta[q], 0.0, nullptr, nullptr, nullptr, nullptr, 0.0);
    b.delta[q] = law.d - r;
    for (int d = 0; d < 3; ++d) b.f[d][q] = c.f[d];
    b.U_n[q] = c.U_n;
    b.P_n[q] = c.P_n;
  }
}
inline __attribute__((always_inline)) void normal_scatter_impl(const NormalBlock& b, std::size_t m, double* F) {
  for (std::size_t q = 0; q < m; ++q) {
    double* Fi = F + 4 * std::size_t(b.i[q]);
    double* Fj = F + 4 * std::size_t(b.j[q]);
    for (int d = 0; d < 3; ++d) { Fj[d] += b.f[d][q]; Fi[d] -= b.f[d][q]; }
  }
}
#if defined(__x86_64__)
template <class L>
__attribute__((target("avx2"))) void normal_block_avx2(const contact::ContactModel& law, NormalBlock& b, std::size_t m,
                                                       double* F) {
  normal_law_of_block_impl<L>(law, b, m);
  for (std::size_t q = 0; q < m; ++q) {
    double* Fi = F + 4 * std::size_t(b.i[q]);
    double* Fj = F + 4 * std::size_t(b.j[q]);
    const __m256d f = _mm256_set_pd(0.0, b.f[2][q], b.f[1][q], b.f[0][q]);
    _mm256_storeu_pd(Fj, _mm256_add_pd(_mm256_loadu_pd(Fj), f));
    _mm256_storeu_pd(Fi, _mm256_sub_pd(_mm256_loadu_pd(Fi), f));
  }
}
#endif
// Steps (2) and (3)'s forces.
template <class L>
void normal_block(const contact::ContactModel& law, NormalBlock& b, std::size_t m, double* F) {
#if defined(__x86_64__)
  if (g_law_loop_avx2.load(std::memory_order_relaxed)) return normal_block_avx2<L>(law, b, m, F);
#endif
  normal_law_of_block_impl<L>(law, b, m);  // baseline x86-64
  normal_scatter_impl(b, m, F);
}

// The quadruples' force sums into p's force arrays, each quadruple zeroed behind.
void unpack_forces(Particles& p, double* F) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    double* Fi = F + 4 * i;
    p.fx[i] = Fi[0]; p.fy[i] = Fi[1]; p.fz[i] = Fi[2];
    Fi[0] = Fi[1] = Fi[2] = 0.0;
  }
}

template <class L>
ForceSummary normal_force_loop(Particles& p, const PairData& a, const contact::ContactModel& law, double* F) {
  NormalBlock b;  // ~7 KB on the stack: stays in L1
  double U = 0.0, P = 0.0, max_overlap = 0.0;
  std::size_t n_contacts = 0;
  for (std::size_t k = 0; k < a.n;) {
    const std::size_t m = gather_block(a, k, law.d, n_contacts, max_overlap, [&](const Separation& s, std::size_t cand,
                                                                                 std::size_t m) {  // (1)
      const int i = s.i, j = s.j;
      b.i[m] = i; b.j[m] = j;
      b.dx[m] = s.dx; b.dy[m] = s.dy; b.dz[m] = s.dz; b.r2[m] = s.r2;
      b.dv[0][m] = a.vx[j] - a.vx[i]; b.dv[1][m] = a.vy[j] - a.vy[i]; b.dv[2][m] = a.vz[j] - a.vz[i];
      b.eta[m] = a.eta[cand];
    });
    normal_block<L>(law, b, m, F);  // (2) and (3)
    for (std::size_t q = 0; q < m; ++q) {
      max_overlap = std::max(max_overlap, b.delta[q]);
      U += b.U_n[q];
      P += b.P_n[q];
    }
  }
  unpack_forces(p, F);
  ForceSummary sum;
  sum.U_elastic = U;
  sum.P_dissipation = P;
  sum.max_overlap = max_overlap;
  sum.n_contacts = n_contacts;
  return sum;
}

// Pass 1 of the threaded path: every candidate's terms into per-pair
// buffers, zeros for a candidate out of contact. hist[k]: candidate k's
// histories (nullptrs: none), found by a serial walk before.
template <class L>
void pair_terms_parallel(const PairData& a, const contact::ContactModel& law_in, int threads, const HistoryEntry* hist,
                         double dt, detail::PairBuffers& g) {
  const contact::ContactModel law = law_in;
  const long long np = (long long)a.n;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long kk = 0; kk < np; ++kk) {
    const std::size_t k = std::size_t(kk);
    const Separation s = separation(a, k);
    ContactTerm t;
    g.state[k] = 0;
    if (s.r2 < a.d2) {
      t = contact_term<L>(a, law, k, s, L::friction ? hist[k] : HistoryEntry{}, dt);
      g.state[k] = t.normal ? 1 : 2;
    } else {  // zeros: change no bit of the sums (see compute_forces_threaded)
      t.delta = 0.0;
      t.c = contact::zero_pair_force();
    }
    const contact::PairForce& c = t.c;
    g.f[3 * k] = c.f[0]; g.f[3 * k + 1] = c.f[1]; g.f[3 * k + 2] = c.f[2];
    g.U[k] = c.U_n; g.P[k] = c.P_n; g.delta[k] = t.delta;
    if constexpr (L::friction) {
      for (int q = 0; q < 3; ++q) {
        g.torque[3 * k + q] = c.torque[q];
        g.xi[3 * k + q] = c.xi[q];
      }
      g.U_t[k] = c.U_t; g.P_t[k] = c.P_t; g.E_slide[k] = c.E_slide; g.sliding[k] = c.sliding;
      g.near_limit[k] = c.near_limit;
    }
    if constexpr (L::rolling) {
      for (int q = 0; q < 3; ++q) {
        g.torque_roll[3 * k + q] = c.torque_roll[q];
        g.roll[3 * k + q] = c.roll[q];
      }
      g.U_r[k] = c.U_r; g.P_r[k] = c.P_r; g.E_slide_r[k] = c.E_slide_r;
    }
  }
}
}  // namespace

detail::PairData CellListEngine::pair_data(const Particles& p) const {
  return PairData{p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                  p.wx.data(), p.wy.data(), p.wz.data(),
                  pair_i_.data(), pair_j_.data(), shift_x_.data(), shift_y_.data(), shift_z_.data(), pair_eta_.data(),
                  pair_m_eff_.data(), model_.d * model_.d, pair_i_.size()};
}

ForceSummary CellListEngine::compute_forces(Particles& p, const ContactHistory& history, ContactHistory& next,
                                            double dt_history) {
  if (needs_rebuild(p)) rebuild(p);
  // The serial frictional loop's HistoryWriter overwrites next from its start
  // and cuts it to what it wrote: next is not cleared first, so that growing
  // it to the candidate count zero-fills only what lies beyond its old size
  // (the integrator swaps the two histories: that of two steps before).
  const bool writer_fills_next = model_.friction() && threads_ == 1;
  if (!writer_fills_next) next.clear();
  if (threads_ > 1) return compute_forces_threaded(p, history, next, dt_history);
  const PairData a = pair_data(p);
  if (acc_force_.size() != 4 * p.size()) {  // the sums start at zero in the quadruples (and are left at zero)
    acc_force_.assign(4 * p.size(), 0.0);
    acc_torque_.assign(4 * p.size(), 0.0);
  }
  return contact::dispatch(model_, [&](auto law) {
    using L = decltype(law);
    if constexpr (L::friction)
      return friction_force_loop<L>(p, a, model_, history, next, dt_history, acc_force_.data(), acc_torque_.data());
    else return normal_force_loop<L>(p, a, model_, acc_force_.data());
  });
}

// Pass 1 (threads over pairs): each candidate's terms (contact_term, as the
// serial loop computes them), zeros for a candidate out of contact. Pass 2
// (threads over particles): each particle adds its pairs' forces in ascending
// pair order with their signs, the serial loop's additions in the serial
// loop's order (fx[j] += g for the pair's j, fx[i] -= g, i.e. += (-1) g, for
// its i), and likewise the torques (the tangential one the same on both
// spheres of a pair, the rolling one added on i and subtracted on j). The
// zeros of pairs out of contact change no bit (as in the serial loop). Pass
// 3 (serial, over pairs): U, P, the largest overlap, the counts and the new
// histories in pair order, zeros again changing nothing. No branch on
// contact in pass 2 (it would be mispredicted about every other pair).
ForceSummary CellListEngine::compute_forces_threaded(Particles& p, const ContactHistory& history, ContactHistory& next,
                                                     double dt) {
  const std::size_t np = pair_i_.size(), n = p.size();
  const bool friction = model_.friction(), rolling = model_.rolling_on();
  detail::PairBuffers& g = buffers_;
  g.resize(np, friction, rolling);
  const PairData a = pair_data(p);
  if (friction) {  // each candidate's histories, by one walk in pair order
    hist_of_pair_.assign(np, HistoryEntry{});
    HistoryCursor cursor(history);
    for (std::size_t k = 0; k < np; ++k) {
      const Separation s = separation(a, k);
      if (s.r2 < a.d2) hist_of_pair_[k] = cursor.find_entry(key_of(s));
    }
  }
  const HistoryEntry* hist = hist_of_pair_.data();
  contact::dispatch(model_, [&](auto law) { pair_terms_parallel<decltype(law)>(a, model_, threads_, hist, dt, g); });
  double* fx = p.fx.data(); double* fy = p.fy.data(); double* fz = p.fz.data();
  double* tx = p.tx.data(); double* ty = p.ty.data(); double* tz = p.tz.data();
  const long long n_ll = (long long)n;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (long long ii = 0; ii < n_ll; ++ii) {
    const std::size_t i = std::size_t(ii);
    double ax = 0.0, ay = 0.0, az = 0.0;
    for (std::int32_t m = inc_start_[i]; m < inc_start_[i + 1]; ++m) {
      const std::size_t k = std::size_t(inc_pair_[std::size_t(m)]);
      const double sgn = inc_sign_[std::size_t(m)];
      const double* f = &g.f[3 * k];
      ax += sgn * f[0]; ay += sgn * f[1]; az += sgn * f[2];
    }
    fx[i] = ax; fy[i] = ay; fz[i] = az;
    if (friction) {
      double bx = 0.0, by = 0.0, bz = 0.0;
      for (std::int32_t m = inc_start_[i]; m < inc_start_[i + 1]; ++m) {
        const std::size_t k = std::size_t(inc_pair_[std::size_t(m)]);
        const double* t = &g.torque[3 * k];
        bx += t[0]; by += t[1]; bz += t[2];
        if (rolling) {  // on the pair's i (sign -1): + torque_roll; on its j: - torque_roll
          const double* tr = &g.torque_roll[3 * k];
          if (inc_sign_[std::size_t(m)] < 0) { bx += tr[0]; by += tr[1]; bz += tr[2]; }
          else { bx -= tr[0]; by -= tr[1]; bz -= tr[2]; }
        }
      }
      tx[i] = bx; ty[i] = by; tz[i] = bz;
    }
  }
  ForceSummary sum;
  double U = 0.0, P = 0.0, max_overlap = 0.0;
  std::size_t n_contacts = 0;
  for (std::size_t k = 0; k < np; ++k) {
    n_contacts += g.state[k] != 0;
    max_overlap = std::max(max_overlap, g.delta[k]);
    U += g.U[k];
    P += g.P[k];
  }
  sum.U_elastic = U; sum.P_dissipation = P; sum.max_overlap = max_overlap; sum.n_contacts = n_contacts;
  if (friction) {
    for (std::size_t k = 0; k < np; ++k) {
      if (g.state[k] != 1) continue;
      sum.U_tangential += g.U_t[k]; sum.P_tangential += g.P_t[k]; sum.E_slide += g.E_slide[k];
      sum.n_sliding += g.sliding[k];
      sum.n_near_limit += g.near_limit[k];
      const std::uint64_t key = pair_key(std::uint32_t(pair_i_[k]), std::uint32_t(pair_j_[k]));
      if (rolling) {
        sum.U_rolling += g.U_r[k]; sum.P_rolling += g.P_r[k]; sum.E_slide_rolling += g.E_slide_r[k];
        next.push_back(key, &g.xi[3 * k], &g.roll[3 * k]);
      } else {
        next.push_back(key, g.xi[3 * k], g.xi[3 * k + 1], g.xi[3 * k + 2]);
      }
    }
  }
  return sum;
}

std::vector<std::pair<int, int>> CellListEngine::contact_pairs(const Particles& p) {
  if (needs_rebuild(p)) rebuild(p);
  std::vector<std::pair<int, int>> out;
  const PairData a = pair_data(p);
  for (std::size_t k = 0; k < a.n; ++k) {
    const Separation s = separation(a, k);
    if (s.r2 < a.d2) out.emplace_back(s.i, s.j);
  }
  return out;  // ascending already: the list is kept in canonical (i, j) order
}

bool law_loop_avx2() { return g_law_loop_avx2.load(); }
void set_law_loop_avx2(bool on) {
  if (on && !cpu_has_avx2()) throw std::invalid_argument("cell_list engine: this CPU has no AVX2");
  g_law_loop_avx2.store(on);
}

}  // namespace granref
