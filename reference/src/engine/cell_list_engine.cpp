#include "granref/engine/cell_list_engine.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "granref/contact/dispatch.hpp"
#include "granref/contact/law_block.hpp"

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
    : box_(config.box), model_(config.model), skin_(config.skin), r_list_(config.model.max_contact_distance() + config.skin),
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
      const contact::PairConstants c = model_.pair_constants(p, std::size_t(a), std::size_t(cand.j));
      pair_eta_.push_back(c.eta);
      pair_m_eff_.push_back(c.m_eff);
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
// What the force loops read: the particle arrays, the candidate pairs and
// their constants, copied into locals once per evaluation (nothing is
// reloaded per pair).
struct PairData {
  const double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;
  const std::int32_t *i, *j;
  const double *shift_x, *shift_y, *shift_z, *eta, *m_eff;
  const Particles* p;  // for the law's per-particle inputs (radii)
  std::size_t n;
};
}  // namespace detail

namespace {
using contact::kBlock;
using contact::LawBlock;
using detail::PairData;

// Candidate k = (i, j)'s separation (x_j - x_i with the stored periodic
// shift; +0 in z when z is open, which changes no bit) and r^2.
struct Separation {
  int i, j;
  double dx, dy, dz, r2;
};
// (Forced inline: with many Law instantiations calling it, GCC 12 stopped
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

std::uint64_t key_of(int i, int j) { return pair_key(std::uint32_t(i), std::uint32_t(j)); }

// Candidate k's law inputs.
template <class L>
inline __attribute__((always_inline)) typename L::Inputs inputs_of(const contact::ContactModel& law, const PairData& a,
                                                                   std::size_t k, int i, int j) {
  return L::inputs(law, contact::PairConstants{a.eta[k], a.m_eff[k]}, *a.p, std::size_t(i), std::size_t(j));
}

// One particle's force or torque sum, an (x, y, z, 0) quadruple: each term
// the same IEEE addition as on separate x, y, z arrays (the fourth lane adds
// zeros). Componentwise, and with one 4-wide operation (AVX2).
struct QuadSum {
  struct V { double x, y, z; };
  static inline __attribute__((always_inline)) V pack(double x, double y, double z) { return {x, y, z}; }
  double* q;
  inline __attribute__((always_inline)) void add(const V& v) { q[0] += v.x; q[1] += v.y; q[2] += v.z; }
  inline __attribute__((always_inline)) void sub(const V& v) { q[0] -= v.x; q[1] -= v.y; q[2] -= v.z; }
};
#if defined(__x86_64__)
struct QuadSumAvx2 {
  using V = QuadSum::V;  // made a 4-wide register where it is added (the same two are formed once)
  static inline __attribute__((always_inline)) V pack(double x, double y, double z) { return {x, y, z}; }
  double* q;
  __attribute__((target("avx2"))) inline void add(const V& v) {
    _mm256_storeu_pd(q, _mm256_add_pd(_mm256_loadu_pd(q), _mm256_set_pd(0.0, v.z, v.y, v.x)));
  }
  __attribute__((target("avx2"))) inline void sub(const V& v) {
    _mm256_storeu_pd(q, _mm256_sub_pd(_mm256_loadu_pd(q), _mm256_set_pd(0.0, v.z, v.y, v.x)));
  }
};
#endif

// The serial loop, in blocks of candidates: (1) the block's contacts at r > 0
// gathered in pair order (gather_block; a contact at r == 0 only counted: it
// adds zeros and keeps no history); (2) the law over them, one independent
// evaluation each, a loop the compiler vectorises (LawBlock::evaluate), then
// each result added to its particles' (x, y, z, 0) force and torque
// quadruples by the law's sign rule, in pair order (evaluate_and_add; copied
// into p by unpack_sums at the end); (3) the results summed into the summary
// and their histories kept, in pair order. Per contact the same operations on
// the same numbers, in pair order, as the threaded path's pass 1 and 2:
// bitwise the same result (tests/unit/test_threads.cpp).
//
// Step (2) is built twice, for AVX2 (4 contacts per instruction) and for
// baseline x86-64 (2, SSE2); the AVX2 build runs where the CPU has it. The two
// are bitwise the same: each lane does the IEEE operations of the source
// (add, multiply, divide, sqrt: correctly rounded at any width) and nothing is
// fused (-ffp-contract=off; FMA is not among AVX2's instructions).
template <class L, class Sum>
inline __attribute__((always_inline)) void add_block_impl(const LawBlock<L>& b, std::size_t m, double* F, double* T) {
  for (std::size_t q = 0; q < m; ++q) {
    const typename L::Result c = b.result(q);
    const std::size_t i = 4 * std::size_t(b.i[q]), j = 4 * std::size_t(b.j[q]);
    L::on_pair(c, Sum{F + i}, Sum{F + j}, Sum{T + i}, Sum{T + j});
  }
}
#if defined(__x86_64__)
template <class L>
__attribute__((target("avx2"))) void evaluate_block_avx2(const contact::ContactModel& law, LawBlock<L>& b,
                                                         std::size_t m, double dt) {
  b.evaluate(law, m, dt);
}
// (flatten: the law's sign rule and QuadSumAvx2's adds inlined here, in AVX2.)
template <class L>
__attribute__((target("avx2"), flatten)) void add_block_avx2(const LawBlock<L>& b, std::size_t m, double* F,
                                                             double* T) {
  add_block_impl<L, QuadSumAvx2>(b, m, F, T);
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
void evaluate_and_add(const contact::ContactModel& law, LawBlock<L>& b, std::size_t m, double dt, double* F, double* T) {
#if defined(__x86_64__)
  if (g_law_loop_avx2.load(std::memory_order_relaxed)) {
    evaluate_block_avx2<L>(law, b, m, dt);
    add_block_avx2<L>(b, m, F, T);
    return;
  }
#endif
  b.evaluate(law, m, dt);  // baseline x86-64
  add_block_impl<L, QuadSum>(b, m, F, T);
}

// Step (1)'s walk: from candidate k on, each contact (the law's contact test)
// counted, and each at r > 0 handed to gather(s, k, m) as the block's m-th,
// until the block is full or the list ends (k is left at the next candidate).
// A contact at r == 0 only counts, with delta = its contact distance: it adds
// zeros (which change no bit, since the sums start at +0 and are never -0,
// and a + (+-0) == a for every other a) and keeps no history. Returns the
// number gathered.
template <class Geometry, class Gather>
inline __attribute__((always_inline)) std::size_t gather_block(const PairData& a, const Geometry& geometry,
                                                              std::size_t& k, std::size_t& n_contacts,
                                                              double& max_overlap, Gather&& gather) {
  std::size_t m = 0;
  for (; k < a.n && m < kBlock; ++k) {
    const Separation s = separation(a, k);
    if (!geometry.touching(s.r2, std::size_t(s.i), std::size_t(s.j))) continue;
    ++n_contacts;
    if (s.r2 == 0.0) {
      max_overlap = std::max(max_overlap, geometry.distance(std::size_t(s.i), std::size_t(s.j)));
      continue;
    }
    gather(s, k, m);
    ++m;
  }
  return m;
}

// The quadruples' sums into p's force arrays and, with torques (T not null),
// its torque arrays, each quadruple zeroed behind (the next evaluation starts
// from zeros, as the arrays did).
void unpack_sums(Particles& p, double* F, double* T) {
  if (!T) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      double* Fi = F + 4 * i;
      p.fx[i] = Fi[0]; p.fy[i] = Fi[1]; p.fz[i] = Fi[2];
      Fi[0] = Fi[1] = Fi[2] = 0.0;
    }
    return;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    double* Fi = F + 4 * i;
    double* Ti = T + 4 * i;
    p.fx[i] = Fi[0]; p.fy[i] = Fi[1]; p.fz[i] = Fi[2];
    p.tx[i] = Ti[0]; p.ty[i] = Ti[1]; p.tz[i] = Ti[2];
    Fi[0] = Fi[1] = Fi[2] = 0.0;
    Ti[0] = Ti[1] = Ti[2] = 0.0;
  }
}

// The histories a law writes (with HistoryWriter's plain stores), none for a
// law without (next then emptied).
template <class L>
struct HistoryOut {
  HistoryOut(ContactHistory& next, std::size_t capacity)
      : writer(next, L::history_width > 0 ? capacity : 0, L::history_width > 3) {}  // 6: xi and the rolling psi
  HistoryWriter writer;
};

template <class L>
ForceSummary serial_force_loop(Particles& p, const PairData& a, const contact::ContactModel& law_in,
                               const ContactHistory& history, ContactHistory& next, double dt, double* F, double* T) {
  LawBlock<L> b;  // ~7-26 KB on the stack, by the law: stays in L1
  const contact::ContactModel law = law_in;  // a local copy: the stores into F and T cannot alias it
  const typename L::Geometry geometry = L::geometry(law, p);
  HistoryCursor cursor(history);
  HistoryOut<L> kept(next, a.n);
  ForceSummary sum;  // a local (not the return slot): its sums stay in registers
  double max_overlap = 0.0;
  std::size_t n_contacts = 0;
  for (std::size_t k = 0; k < a.n;) {
    const std::size_t m = gather_block(a, geometry, k, n_contacts, max_overlap,
                                       [&](const Separation& s, std::size_t cand, std::size_t m) {  // (1)
      const int i = s.i, j = s.j;
      const HistoryEntry old = L::history_width > 0 ? cursor.find_entry(key_of(i, j)) : HistoryEntry{};
      b.set(m, i, j, s.dx, s.dy, s.dz, s.r2, geometry.distance(std::size_t(i), std::size_t(j)),
            {a.vx[j] - a.vx[i], a.vy[j] - a.vy[i], a.vz[j] - a.vz[i]}, inputs_of<L>(law, a, cand, i, j),
            {a.wx[i], a.wy[i], a.wz[i]}, {a.wx[j], a.wy[j], a.wz[j]}, old);
    });
    evaluate_and_add<L>(law, b, m, dt, F, T);  // (2)
    for (std::size_t q = 0; q < m; ++q) {      // (3)
      max_overlap = std::max(max_overlap, b.delta[q]);
      const typename L::Result c = b.result(q);
      L::accumulate(c, sum);
      L::keep(c, key_of(b.i[q], b.j[q]), kept.writer);
    }
  }
  kept.writer.finish();
  unpack_sums(p, F, law.friction() ? T : nullptr);
  ForceSummary out = sum;
  out.max_overlap = max_overlap;
  out.n_contacts = n_contacts;
  return out;
}

// One particle's force or torque sum in local variables (the threaded path's pass 2).
struct LocalSum {
  struct V { double x, y, z; };
  static V pack(double a, double b, double c) { return {a, b, c}; }
  double x = 0.0, y = 0.0, z = 0.0;
  void add(const V& v) { x += v.x; y += v.y; z += v.z; }
  void sub(const V& v) { x -= v.x; y -= v.y; z -= v.z; }
};

// The threaded path for law L. Pass 1 (threads over pairs): each candidate's
// result (the kinematics and the law as the serial loop computes them), a
// zero result for a candidate out of contact. Pass 2 (threads over
// particles): each particle adds its pairs' results in ascending pair order
// by the law's sign rule, as the serial loop's additions into that particle
// in the serial loop's order; zero results change no bit. Pass 3 (serial,
// over pairs): the contact count, the largest overlap, the summary's sums and
// the new histories in pair order.
template <class L>
ForceSummary threaded_force_loop(Particles& p, const PairData& a, const contact::ContactModel& law_in, int threads,
                                 const HistoryEntry* hist, double dt, std::vector<std::max_align_t>& buffer,
                                 std::vector<double>& delta, std::vector<std::uint8_t>& state,
                                 const std::vector<std::int32_t>& inc_start, const std::vector<std::int32_t>& inc_pair,
                                 const std::vector<double>& inc_sign, ContactHistory& next) {
  using Result = typename L::Result;
  const contact::ContactModel law = law_in;
  const typename L::Geometry geometry = L::geometry(law, p);
  const std::size_t np = a.n, n = p.size();
  buffer.resize((np * sizeof(Result) + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t) + 1);
  Result* res = reinterpret_cast<Result*>(buffer.data());
  delta.resize(np);
  state.resize(np);
  const long long np_ll = (long long)np;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long kk = 0; kk < np_ll; ++kk) {
    const std::size_t k = std::size_t(kk);
    const Separation s = separation(a, k);
    const std::size_t i = std::size_t(s.i), j = std::size_t(s.j);
    state[k] = 0;
    delta[k] = 0.0;
    res[k] = L::zero_result();
    if (!geometry.touching(s.r2, i, j)) continue;
    const double r = std::sqrt(s.r2);
    delta[k] = geometry.distance(i, j) - r;
    state[k] = 2;  // in contact at r = 0: no normal, no force, no history
    if (r == 0.0) continue;
    state[k] = 1;
    const double dv[3] = {a.vx[j] - a.vx[i], a.vy[j] - a.vy[i], a.vz[j] - a.vz[i]};
    const double w_i[3] = {a.wx[i], a.wy[i], a.wz[i]}, w_j[3] = {a.wx[j], a.wy[j], a.wz[j]};
    const contact::PairKinematics kin = contact::separation_kinematics(s.dx, s.dy, s.dz, r, geometry.distance(i, j), dv);
    res[k] = L::evaluate(law, kin, inputs_of<L>(law, a, k, s.i, s.j), w_i, w_j, hist[k].xi, hist[k].roll, dt);
  }
  double* fx = p.fx.data(); double* fy = p.fy.data(); double* fz = p.fz.data();
  double* tx = p.tx.data(); double* ty = p.ty.data(); double* tz = p.tz.data();
  const bool torques = law.friction();
  const long long n_ll = (long long)n;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long ii = 0; ii < n_ll; ++ii) {
    const std::size_t i = std::size_t(ii);
    LocalSum F, T;
    for (std::int32_t m = inc_start[i]; m < inc_start[i + 1]; ++m) {
      const Result& c = res[std::size_t(inc_pair[std::size_t(m)])];
      if (inc_sign[std::size_t(m)] < 0) L::on_i(c, F, T);  // particle i is the pair's i
      else L::on_j(c, F, T);
    }
    fx[i] = F.x; fy[i] = F.y; fz[i] = F.z;
    if (torques) { tx[i] = T.x; ty[i] = T.y; tz[i] = T.z; }
  }
  ForceSummary sum;
  contact::HistoryAppender kept{next};
  for (std::size_t k = 0; k < np; ++k) {
    sum.n_contacts += state[k] != 0;
    sum.max_overlap = std::max(sum.max_overlap, delta[k]);
    if (state[k] != 1) continue;
    L::accumulate(res[k], sum);
    L::keep(res[k], key_of(a.i[k], a.j[k]), kept);
  }
  return sum;
}
}  // namespace

detail::PairData CellListEngine::pair_data(const Particles& p) const {
  return PairData{p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                  p.wx.data(), p.wy.data(), p.wz.data(),
                  pair_i_.data(), pair_j_.data(), shift_x_.data(), shift_y_.data(), shift_z_.data(), pair_eta_.data(),
                  pair_m_eff_.data(), &p, pair_i_.size()};
}

ForceSummary CellListEngine::compute_forces(Particles& p, const ContactHistory& history, ContactHistory& next,
                                            double dt_history) {
  if (needs_rebuild(p)) rebuild(p);
  // The serial loop's HistoryWriter overwrites next from its start and cuts
  // it to what it wrote: next is not cleared first, so that growing it to the
  // candidate count zero-fills only what lies beyond its old size (the
  // integrator swaps the two histories: that of two steps before).
  if (threads_ > 1) {
    next.clear();
    return compute_forces_threaded(p, history, next, dt_history);
  }
  const PairData a = pair_data(p);
  if (acc_force_.size() != 4 * p.size()) {  // the sums start at zero in the quadruples (and are left at zero)
    acc_force_.assign(4 * p.size(), 0.0);
    acc_torque_.assign(4 * p.size(), 0.0);
  }
  return contact::dispatch(model_, [&](auto law) {
    return serial_force_loop<decltype(law)>(p, a, model_, history, next, dt_history, acc_force_.data(),
                                            acc_torque_.data());
  });
}

// The threaded path (threaded_force_loop), after each candidate's histories
// are found by one serial walk in pair order.
ForceSummary CellListEngine::compute_forces_threaded(Particles& p, const ContactHistory& history, ContactHistory& next,
                                                     double dt) {
  const std::size_t np = pair_i_.size();
  const PairData a = pair_data(p);
  hist_of_pair_.assign(np, HistoryEntry{});
  if (model_.friction()) {
    HistoryCursor cursor(history);
    contact::dispatch(model_, [&](auto law) {
      const typename decltype(law)::Geometry geometry = decltype(law)::geometry(model_, p);
      for (std::size_t k = 0; k < np; ++k) {
        const Separation s = separation(a, k);
        if (geometry.touching(s.r2, std::size_t(s.i), std::size_t(s.j))) hist_of_pair_[k] = cursor.find_entry(key_of(s.i, s.j));
      }
    });
  }
  return contact::dispatch(model_, [&](auto law) {
    return threaded_force_loop<decltype(law)>(p, a, model_, threads_, hist_of_pair_.data(), dt, buffers_.result,
                                              buffers_.delta, buffers_.state, inc_start_, inc_pair_, inc_sign_, next);
  });
}

std::vector<std::pair<int, int>> CellListEngine::contact_pairs(const Particles& p) {
  if (needs_rebuild(p)) rebuild(p);
  std::vector<std::pair<int, int>> out;
  const PairData a = pair_data(p);
  contact::dispatch(model_, [&](auto law) {
    const typename decltype(law)::Geometry geometry = decltype(law)::geometry(model_, p);
    for (std::size_t k = 0; k < a.n; ++k) {
      const Separation s = separation(a, k);
      if (geometry.touching(s.r2, std::size_t(s.i), std::size_t(s.j))) out.emplace_back(s.i, s.j);
    }
  });
  return out;  // ascending already: the list is kept in canonical (i, j) order
}

bool law_loop_avx2() { return g_law_loop_avx2.load(); }
void set_law_loop_avx2(bool on) {
  if (on && !cpu_has_avx2()) throw std::invalid_argument("cell_list engine: this CPU has no AVX2");
  g_law_loop_avx2.store(on);
}

}  // namespace granref
