#include "granref/scene/plate.hpp"

#include "granref/core/box.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "granref/core/random.hpp"

namespace granref {
namespace {

// Periodic covering check of grid points, with the plate grains bucketed in
// cells at least h wide so that only the 3 x 3 cells around a point matter.
struct Coverage {
  const PlateLayout& plate;
  const PlateSpec& spec;
  double g;
  double h;
  int ncx, ncy;
  std::vector<std::vector<int>> cells;

  Coverage(const PlateLayout& p, const PlateSpec& sp, double g_, double h_)
      : plate(p), spec(sp), g(g_), h(h_),
        ncx(std::max(1, int(std::floor(sp.Lx / h_)))), ncy(std::max(1, int(std::floor(sp.Ly / h_)))),
        cells(std::size_t(ncx) * ncy) {
    for (std::size_t k = 0; k < p.x.size(); ++k) cells[cell_of(p.x[k], p.y[k])].push_back(int(k));
  }
  int cell_of(double x, double y) const {
    const Box box{spec.Lx, spec.Ly};
    const double xw = box.wrap(x, 0), yw = box.wrap(y, 1);
    return std::min(ncy - 1, int(yw / (spec.Ly / ncy))) * ncx + std::min(ncx - 1, int(xw / (spec.Lx / ncx)));
  }
  void move(int k, double old_x, double old_y) {
    auto& from = cells[cell_of(old_x, old_y)];
    from.erase(std::find(from.begin(), from.end(), k));
    cells[cell_of(plate.x[k], plate.y[k])].push_back(k);
  }
  double radius(std::size_t k) const {
    const double dz = plate.s[k] - 0.5 * spec.roughness;
    return std::sqrt(std::max(0.0, h * h - dz * dz));
  }
  // Margin at one point: best (r_k - dist_k) over nearby plate grains, minus g/sqrt(2).
  double margin_at(double px, double py) const {
    double best = -h;  // no grain within h: uncovered by at least... (any negative value will do)
    const int cx = std::min(ncx - 1, int(px / (spec.Lx / ncx))), cy = std::min(ncy - 1, int(py / (spec.Ly / ncy)));
    int seen[9], n_seen = 0;
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        const int c = ((cy + oy + ncy) % ncy) * ncx + (cx + ox + ncx) % ncx;
        if (std::find(seen, seen + n_seen, c) != seen + n_seen) continue;  // small boxes wrap onto one cell
        seen[n_seen++] = c;
        for (int k : cells[c]) {
          // both points lie in [0, L): one conditional wrap gives the nearest image
          double dx = plate.x[k] - px, dy = plate.y[k] - py;
          if (dx > 0.5 * spec.Lx) dx -= spec.Lx; else if (dx < -0.5 * spec.Lx) dx += spec.Lx;
          if (dy > 0.5 * spec.Ly) dy -= spec.Ly; else if (dy < -0.5 * spec.Ly) dy += spec.Ly;
          best = std::max(best, radius(k) - std::sqrt(dx * dx + dy * dy));
        }
      }
    return best - g / std::sqrt(2.0);
  }
  // Minimum margin over grid points within distance w of (cx, cy) (w < 0: all).
  double min_margin(double cx, double cy, double w) const {
    const int nx = int(std::ceil(spec.Lx / g)), ny = int(std::ceil(spec.Ly / g));
    const double gx = spec.Lx / nx, gy = spec.Ly / ny;
    int i0 = 0, i1 = nx - 1, j0 = 0, j1 = ny - 1;
    if (w >= 0) {  // only the grid indices around the window (wrapped below)
      i0 = int(std::floor((cx - w) / gx)) - 1; i1 = int(std::ceil((cx + w) / gx)) + 1;
      j0 = int(std::floor((cy - w) / gy)) - 1; j1 = int(std::ceil((cy + w) / gy)) + 1;
      if (i1 - i0 + 1 > nx) { i0 = 0; i1 = nx - 1; }
      if (j1 - j0 + 1 > ny) { j0 = 0; j1 = ny - 1; }
    }
    double worst = 1e300;
    for (int ii = i0; ii <= i1; ++ii)
      for (int jj = j0; jj <= j1; ++jj) {
        const int i = ((ii % nx) + nx) % nx, j = ((jj % ny) + ny) % ny;
        const double px = (i + 0.5) * gx, py = (j + 0.5) * gy;
        if (w >= 0) {
          double dx = px - cx, dy = py - cy, dz = 0.0;
          Box{spec.Lx, spec.Ly}.minimum_image(dx, dy, dz);
          if (dx * dx + dy * dy > w * w) continue;
        }
        worst = std::min(worst, margin_at(px, py));
      }
    return worst;
  }
};

}  // namespace

double plate_covering_margin(const PlateLayout& plate, const PlateSpec& spec, double g) {
  const Coverage cov(plate, spec, g, spec.d - spec.block_overlap);
  return cov.min_margin(0, 0, -1.0);
}

PlateLayout make_tight_plate(const PlateSpec& spec) {
  const int n = int(std::lround(spec.density * spec.Lx * spec.Ly));
  const double h = spec.d - spec.block_overlap;
  if (n < 1) throw std::invalid_argument("scene.plate_density gives no plate grain");
  if (!(h > 0.5 * spec.roughness))
    throw std::invalid_argument("scene.plate_roughness/2 must be below d - plate_block_overlap");
  Rng rng(spec.seed, rng_stream::plate_roughness + spec.stream);
  PlateLayout plate;
  // Jittered lattice: nx x ny sites, nx/ny close to Lx/Ly.
  const int nx = std::max(1, int(std::lround(std::sqrt(n * spec.Lx / spec.Ly))));
  const int ny = (n + nx - 1) / nx;
  for (int k = 0; k < n; ++k) {
    const int i = k % nx, j = k / nx;
    plate.x.push_back((i + 0.5) * spec.Lx / nx);
    plate.y.push_back((j + 0.5) * spec.Ly / ny);
    plate.s.push_back(rng.uniform(0.0, spec.roughness));
  }
  const double g = 0.05;
  Coverage cov(plate, spec, g, h);
  if (cov.min_margin(0, 0, -1.0) < 0.0)
    throw std::invalid_argument("scene.plate_density = " + std::to_string(spec.density) +
                                " is too low for a tight plate with plate_block_overlap = " +
                                std::to_string(spec.block_overlap));
  // Monte Carlo randomisation: a move is kept only if the plane stays covered
  // near the grain's old position (the only place it can lose coverage).
  const int sweeps = 10;
  const double step = 0.3 * spec.d;
  for (int sweep = 0; sweep < sweeps; ++sweep)
    for (int k = 0; k < n; ++k) {
      const double ox = plate.x[k], oy = plate.y[k];
      double nx_ = ox + rng.uniform(-step, step), ny_ = oy + rng.uniform(-step, step);
      nx_ = Box{spec.Lx, spec.Ly}.wrap(nx_, 0);
      ny_ = Box{spec.Lx, spec.Ly}.wrap(ny_, 1);
      plate.x[k] = nx_; plate.y[k] = ny_;
      cov.move(k, ox, oy);
      if (cov.min_margin(ox, oy, h + g) < 0.0) {  // rejected: put it back
        plate.x[k] = ox; plate.y[k] = oy;
        cov.move(k, nx_, ny_);
      }
    }
  return plate;
}

}  // namespace granref
