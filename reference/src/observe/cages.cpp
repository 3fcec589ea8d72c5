#include "granref/observe/cages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace granref {
namespace {

// The largest bitmap one fill may use (bytes): a cage that a finer grid
// finds winding beyond its coarser bounding box stops refining there.
constexpr long long kMaxBoxCells = 1LL << 26;

struct Obstacle {
  double x, y, z;  // relative to the start of the fill
};

// Cells -n..n per axis around the start, of which the fill may use those in
// [lo, hi] per axis (a bounding box known from a coarser fill, or the whole
// search box).
struct CellRange {
  std::array<int, 3> lo, hi;
};

struct Fill {
  long long cells = 0;   // free cells reached; -1: reached the edge of the search box
  bool hit_box = false;  // reached the edge of the given bounding box (inside the search box)
  CellRange used{};      // bounding box of the cells reached
};

// One flood fill at spacing h over a dense bitmap of the bounding box.
Fill fill(const std::vector<Obstacle>& obs, double d2, int n, double h, const CellRange& box) {
  const int nx = box.hi[0] - box.lo[0] + 1, ny = box.hi[1] - box.lo[1] + 1, nz = box.hi[2] - box.lo[2] + 1;
  std::vector<std::uint8_t> seen(std::size_t(nx) * ny * nz, 0);
  auto index = [&](int a, int b, int c) {
    return (std::size_t(a - box.lo[0]) * ny + std::size_t(b - box.lo[1])) * nz + std::size_t(c - box.lo[2]);
  };
  auto free_at = [&](int a, int b, int c) {
    const double x = a * h, y = b * h, z = c * h;
    for (const Obstacle& o : obs) {
      const double dx = x - o.x, dy = y - o.y, dz = z - o.z;
      if (dx * dx + dy * dy + dz * dz < d2) return false;
    }
    return true;
  };
  Fill f;
  f.used = {{0, 0, 0}, {0, 0, 0}};
  std::vector<std::array<int, 3>> stack = {{0, 0, 0}};  // the start is free (pushed out of any overlap)
  seen[index(0, 0, 0)] = 1;
  const int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!stack.empty()) {
    const auto c = stack.back();
    stack.pop_back();
    ++f.cells;
    for (int k = 0; k < 3; ++k) {
      f.used.lo[k] = std::min(f.used.lo[k], c[k]);
      f.used.hi[k] = std::max(f.used.hi[k], c[k]);
    }
    for (const auto& dv : dirs) {
      const std::array<int, 3> m = {c[0] + dv[0], c[1] + dv[1], c[2] + dv[2]};
      for (int k = 0; k < 3; ++k) {
        if (std::abs(m[k]) > n) { f.cells = -1; return f; }
      }
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside = inside && m[k] >= box.lo[k] && m[k] <= box.hi[k];
      if (!inside) {
        if (!free_at(m[0], m[1], m[2])) continue;
        f.hit_box = true;  // the cage goes on beyond the box: the caller widens it
        return f;
      }
      std::uint8_t& s = seen[index(m[0], m[1], m[2])];
      if (s) continue;
      s = 1;
      if (free_at(m[0], m[1], m[2])) stack.push_back(m);
    }
  }
  return f;
}

}  // namespace

Cage cage_of(const System& s, std::size_t i, const std::vector<int>& is_rattler, double half_width,
             long long min_cells) {
  const double d = s.contact.d;
  std::vector<Obstacle> obs;
  const double reach = half_width * std::sqrt(3.0) + d;
  for (std::size_t j = 0; j < s.p.size(); ++j) {
    if (j == i || is_rattler[j]) continue;
    double dx = s.p.x[j] - s.p.x[i], dy = s.p.y[j] - s.p.y[i], dz = s.p.z[j] - s.p.z[i];
    s.box.minimum_image(dx, dy, dz);
    if (dx * dx + dy * dy + dz * dz < reach * reach) obs.push_back({dx, dy, dz});
  }
  // A rattler is often in a contact at the moment of measurement, its centre
  // slightly inside an obstacle's exclusion sphere: start the fill from the
  // nearest free point instead, found by pushing the centre out of each
  // overlap in turn (overlaps are ~1e-3 d; a few sweeps settle it).
  double sx = 0, sy = 0, sz = 0;
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool moved = false;
    for (const Obstacle& o : obs) {
      const double dx = sx - o.x, dy = sy - o.y, dz = sz - o.z;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= d || r == 0.0) continue;
      const double push = (d - r) * (1.0 + 1e-9) / r;
      sx += dx * push; sy += dy * push; sz += dz * push;
      moved = true;
    }
    if (!moved) break;
  }
  for (Obstacle& o : obs) { o.x -= sx; o.y -= sy; o.z -= sz; }  // the grid is centred on the start

  Cage c;
  double h = 0.02 * d, v_prev = -1.0;
  CellRange prev_used{};     // the last fill's cells, in its own units
  double prev_h = 0.0;
  for (int level = 0; level < 8; ++level, h *= 0.5) {
    const int n = int(std::ceil(half_width / h));
    // The bounding box of the coarser fill (one coarse cell wider): the cage
    // lies inside it up to a cell; widened whenever the fill reaches its edge.
    CellRange box{{-n, -n, -n}, {n, n, n}};
    int margin = 1;
    Fill f;
    bool too_big = false;
    for (;;) {
      if (level > 0) {
        const double scale = prev_h / h;
        for (int k = 0; k < 3; ++k) {
          box.lo[k] = std::max(-n, int(std::floor((prev_used.lo[k] - margin) * scale)));
          box.hi[k] = std::min(n, int(std::ceil((prev_used.hi[k] + margin) * scale)));
        }
      }
      double box_cells = 1;
      for (int k = 0; k < 3; ++k) box_cells *= double(box.hi[k] - box.lo[k] + 1);
      if (box_cells > double(kMaxBoxCells)) { too_big = true; break; }  // keep the coarser fill, unresolved
      f = fill(obs, d * d, n, h, box);
      if (!f.hit_box) break;
      margin *= 2;
    }
    if (too_big) break;
    if (f.cells < 0) {
      c.open = true;
      c.h = h;
      return c;
    }
    const double v = double(f.cells) * h * h * h;
    c.rel_error = v_prev >= 0 && v > 0 ? std::abs(v - v_prev) / v : 1.0;
    c.free_volume = v;
    c.h = h;
    c.cells = f.cells;
    v_prev = v;
    prev_used = f.used;
    prev_h = h;
    // Resolved: enough cells and the last halving moved v_f by under 5%.
    if (level > 0 && f.cells >= min_cells && c.rel_error < 0.05) {
      c.resolved = true;
      break;
    }
  }
  return c;
}

}  // namespace granref
