#include "granref/engine/cell_list_engine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "granref/contact/spring_dashpot.hpp"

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

CellListEngine::CellListEngine(const EngineConfig& config)
    : box_(config.box), table_(config.table), skin_(config.skin), r_list_(config.table.d + config.skin),
      threads_(config.threads) {
  if (!(skin_ > 0.0)) throw std::invalid_argument("cell_list engine: skin must be > 0");
  if (threads_ < 1) throw std::invalid_argument("cell_list engine: threads must be >= 1");
  // One periodic image per pair within r_list: needs L > 2 r_list.
  if (box_.Lx <= 2.0 * r_list_ || box_.Ly <= 2.0 * r_list_)
    throw std::invalid_argument("cell_list engine: Lx and Ly must exceed 2 (d + skin) = " +
                                std::to_string(2.0 * r_list_));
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
  pair_i_.clear(); pair_j_.clear(); shift_x_.clear(); shift_y_.clear(); pair_eta_.clear();
  if (n == 0) { valid_ = true; ++n_builds_; return; }

  // Cells: at least r_list wide, periodic in x and y, open in z.
  const int ncx = std::max(1, int(std::floor(box_.Lx / r_list_)));
  const int ncy = std::max(1, int(std::floor(box_.Ly / r_list_)));
  const auto [zlo_it, zhi_it] = std::minmax_element(p.z.begin(), p.z.end());
  const double zlo = *zlo_it, zspan = *zhi_it - zlo;
  if (!std::isfinite(zspan)) throw std::runtime_error("cell_list engine: non-finite particle position");
  const int ncz_max = int(std::min<std::size_t>(4 * n + 1, 1u << 20));
  const int ncz = std::max(1, std::min(ncz_max, int(std::floor(zspan / r_list_))));
  const double cx = box_.Lx / ncx, cy = box_.Ly / ncy, cz = std::max(r_list_, zspan / ncz);

  auto cell_of = [&](std::size_t i) {
    const double xw = p.x[i] - box_.Lx * std::floor(p.x[i] / box_.Lx);
    const double yw = p.y[i] - box_.Ly * std::floor(p.y[i] / box_.Ly);
    const int ix = std::min(ncx - 1, int(xw / cx));
    const int iy = std::min(ncy - 1, int(yw / cy));
    const int iz = std::min(ncz - 1, int((p.z[i] - zlo) / cz));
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
  if (grid_ != std::array<int, 3>{ncx, ncy, ncz}) {
    grid_ = {ncx, ncy, ncz};
    cell_nbr_.resize(27 * n_cells);
    cell_nbr_count_.resize(n_cells);
    for (int iz = 0; iz < ncz; ++iz)
      for (int iy = 0; iy < ncy; ++iy)
        for (int ix = 0; ix < ncx; ++ix) {
          const std::size_t c = std::size_t((iz * ncy + iy) * ncx + ix);
          std::int32_t* nb = &cell_nbr_[27 * c];
          int nn = 0;
          for (int oz = -1; oz <= 1; ++oz) {
            const int jz = iz + oz;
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
  const double inv_Lx = 1.0 / box_.Lx, inv_Ly = 1.0 / box_.Ly;
  std::vector<RowCandidate>& row = row_scratch_;
  for (std::size_t ua = 0; ua < n; ++ua) {
    const int a = int(ua);
    const std::size_t c = std::size_t(cell_of_[ua]);
    row.clear();
    for (int k = 0; k < cell_nbr_count_[c]; ++k) {
      const std::size_t nc = std::size_t(cell_nbr_[27 * c + std::size_t(k)]);
      for (std::int32_t m = cell_start_[nc]; m < cell_start_[nc + 1]; ++m) {
        const int b = cell_particles_[std::size_t(m)];
        if (b <= a || !table_.interacts_of(p.body[a], p.body[b])) continue;
        const double dz = p.z[b] - p.z[a];
        if (dz * dz >= r2_list) continue;
        const double raw_x = p.x[b] - p.x[a], raw_y = p.y[b] - p.y[a];
        // The nearest image: for a pair within r_list < L/2, raw * (1/L) and
        // raw / L round to the same integer, the one std::round would give.
        const double sx = -box_.Lx * round_half_away(raw_x * inv_Lx);
        const double sy = -box_.Ly * round_half_away(raw_y * inv_Ly);
        const double dx = raw_x + sx, dy = raw_y + sy;
        if (dx * dx + dy * dy + dz * dz >= r2_list) continue;
        row.push_back({b, sx, sy});
      }
    }
    // Insertion sort by j: rows hold a handful of candidates.
    for (std::size_t u = 1; u < row.size(); ++u)
      for (std::size_t v = u; v > 0 && row[v - 1].j > row[v].j; --v) std::swap(row[v - 1], row[v]);
    for (const auto& cand : row) {
      pair_i_.push_back(a); pair_j_.push_back(cand.j);
      shift_x_.push_back(cand.sx); shift_y_.push_back(cand.sy);
      pair_eta_.push_back(table_.eta_of(p.body[a], p.body[std::size_t(cand.j)]));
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
  const double *x, *y, *z, *vx, *vy, *vz;
  const std::int32_t *i, *j;
  const double *shift_x, *shift_y, *eta;
  double d, d2, k_n, exponent, v_ref;
  bool clamp;
  std::size_t n;
};
}  // namespace detail

namespace {
using detail::PairData;

// Candidate k = (i, j)'s separation (x_j - x_i with the stored periodic shift) and r^2.
struct Separation {
  int i, j;
  double dx, dy, dz, r2;
};
inline Separation separation(const PairData& a, std::size_t k) {
  const int i = a.i[k], j = a.j[k];
  const double dx = a.x[j] - a.x[i] + a.shift_x[k];
  const double dy = a.y[j] - a.y[i] + a.shift_y[k];
  const double dz = a.z[j] - a.z[i];
  return {i, j, dx, dy, dz, dx * dx + dy * dy + dz * dz};
}

// The terms of a candidate in contact (r^2 < d^2), shared by the serial and
// the threaded loop (the same arithmetic in both is what makes them bitwise
// equal): delta = d - r, the force g on j (-g on i), the law's U and P
// (spring_dashpot.hpp). Force, U and P are zero at r == 0, where the normal
// is undefined (counted as a contact, no force). The dashpot sub-model is a
// template parameter: no per-pair branch on it.
struct ContactTerm {
  double delta, gx, gy, gz, U, P;
};
template <bool kPowerDashpot>
inline ContactTerm contact_term(const PairData& a, std::size_t k, const Separation& s) {
  const double r = std::sqrt(s.r2);
  const double delta = a.d - r;
  if (r == 0.0) return {delta, 0.0, 0.0, 0.0, 0.0, 0.0};
  const int i = s.i, j = s.j;
  const double inv_r = 1.0 / r;
  const double nx = s.dx * inv_r, ny = s.dy * inv_r, nz = s.dz * inv_r;
  const double v_n = (a.vx[j] - a.vx[i]) * nx + (a.vy[j] - a.vy[i]) * ny + (a.vz[j] - a.vz[i]) * nz;
  const auto c = kPowerDashpot ? contact::spring_power_dashpot(delta, v_n, a.k_n, a.eta[k], a.exponent, a.v_ref, a.clamp)
                               : contact::spring_dashpot(delta, v_n, a.k_n, a.eta[k], a.clamp);
  return {delta, c.f_n * nx, c.f_n * ny, c.f_n * nz, c.U, c.P};
}

// The serial loop: each contact's force added to j and subtracted from i in
// pair order. (A contact at r == 0 adds zeros, which change no bit: the sums
// start at +0 and are never -0, and a + (+-0) == a for every other a.)
template <bool kPowerDashpot>
ForceSummary force_loop(Particles& p, const PairData& a) {
  double* fx = p.fx.data();
  double* fy = p.fy.data();
  double* fz = p.fz.data();
  double U = 0.0, P = 0.0, max_overlap = 0.0;
  std::size_t n_contacts = 0;
  for (std::size_t k = 0; k < a.n; ++k) {
    const Separation s = separation(a, k);
    if (s.r2 >= a.d2) continue;
    const ContactTerm t = contact_term<kPowerDashpot>(a, k, s);
    ++n_contacts;
    max_overlap = std::max(max_overlap, t.delta);
    const int i = s.i, j = s.j;
    fx[j] += t.gx; fy[j] += t.gy; fz[j] += t.gz;
    fx[i] -= t.gx; fy[i] -= t.gy; fz[i] -= t.gz;
    U += t.U;
    P += t.P;
  }
  ForceSummary sum;
  sum.U_elastic = U;
  sum.P_dissipation = P;
  sum.max_overlap = max_overlap;
  sum.n_contacts = n_contacts;
  return sum;
}

// Pass 1 of the threaded path: every candidate's terms into per-pair
// buffers, zeros for a candidate out of contact.
template <bool kPowerDashpot>
void pair_terms_parallel(const PairData& a, int threads, double* g_f, double* g_U, double* g_P, double* g_delta,
                         std::uint8_t* g_state) {
  const long long np = (long long)a.n;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long long kk = 0; kk < np; ++kk) {
    const std::size_t k = std::size_t(kk);
    const Separation s = separation(a, k);
    ContactTerm t{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    g_state[k] = 0;
    if (s.r2 < a.d2) {
      t = contact_term<kPowerDashpot>(a, k, s);
      g_state[k] = 1;
    }
    g_f[3 * k] = t.gx; g_f[3 * k + 1] = t.gy; g_f[3 * k + 2] = t.gz;
    g_U[k] = t.U; g_P[k] = t.P; g_delta[k] = t.delta;
  }
}
}  // namespace

detail::PairData CellListEngine::pair_data(const Particles& p) const {
  return PairData{p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                  pair_i_.data(), pair_j_.data(), shift_x_.data(), shift_y_.data(), pair_eta_.data(),
                  table_.d, table_.d * table_.d, table_.k_n, table_.dashpot_exponent, table_.v_ref, table_.clamp,
                  pair_i_.size()};
}

ForceSummary CellListEngine::compute_forces(Particles& p) {
  if (needs_rebuild(p)) rebuild(p);
  if (threads_ > 1) return compute_forces_threaded(p);
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  const PairData a = pair_data(p);
  return table_.dashpot_exponent == 0.0 ? force_loop<false>(p, a) : force_loop<true>(p, a);
}

// Pass 1 (threads over pairs): each candidate's terms (contact_term, as the
// serial loop computes them), zeros for a candidate out of contact. Pass 2
// (threads over particles): each particle adds its pairs' forces in ascending
// pair order with their signs, the serial loop's additions in the serial
// loop's order (fx[j] += g for the pair's j, fx[i] -= g, i.e. += (-1) g, for
// its i). The zeros of pairs out of contact change no bit (as in the serial
// loop). Pass 3 (serial, over pairs): U, P, the largest overlap and the count
// in pair order, zeros again changing nothing. No branch on contact in passes
// 2 and 3 (they would be mispredicted about every other pair).
ForceSummary CellListEngine::compute_forces_threaded(Particles& p) {
  const std::size_t np = pair_i_.size(), n = p.size();
  g_f_.resize(3 * np); g_U_.resize(np); g_P_.resize(np); g_delta_.resize(np);
  g_state_.resize(np);
  const PairData a = pair_data(p);
  if (table_.dashpot_exponent == 0.0)
    pair_terms_parallel<false>(a, threads_, g_f_.data(), g_U_.data(), g_P_.data(), g_delta_.data(), g_state_.data());
  else
    pair_terms_parallel<true>(a, threads_, g_f_.data(), g_U_.data(), g_P_.data(), g_delta_.data(), g_state_.data());
  double* fx = p.fx.data(); double* fy = p.fy.data(); double* fz = p.fz.data();
  const long long n_ll = (long long)n;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (long long ii = 0; ii < n_ll; ++ii) {
    const std::size_t i = std::size_t(ii);
    double ax = 0.0, ay = 0.0, az = 0.0;
    for (std::int32_t m = inc_start_[i]; m < inc_start_[i + 1]; ++m) {
      const std::size_t k = std::size_t(inc_pair_[std::size_t(m)]);
      const double sgn = inc_sign_[std::size_t(m)];
      const double* g = &g_f_[3 * k];
      ax += sgn * g[0]; ay += sgn * g[1]; az += sgn * g[2];
    }
    fx[i] = ax; fy[i] = ay; fz[i] = az;
  }
  ForceSummary sum;
  double U = 0.0, P = 0.0, max_overlap = 0.0;
  std::size_t n_contacts = 0;
  for (std::size_t k = 0; k < np; ++k) {
    n_contacts += g_state_[k];
    max_overlap = std::max(max_overlap, g_delta_[k]);
    U += g_U_[k];
    P += g_P_[k];
  }
  sum.U_elastic = U; sum.P_dissipation = P; sum.max_overlap = max_overlap; sum.n_contacts = n_contacts;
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

}  // namespace granref
