#include "granref/observe/cages.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace granref {
namespace {

struct Obstacle {
  double x, y, z;  // relative to the rattler's centre (nearest image)
};

// One flood fill at spacing h; returns the free cells reached, or -1 if the
// fill reached the edge of the box (an open cage).
long long fill(const std::vector<Obstacle>& obs, double d2, double half_width, double h) {
  const int n = int(std::ceil(half_width / h));  // cells -n..n per axis
  auto key = [n](int a, int b, int c) {
    return (std::int64_t(a + n) * (2 * n + 1) + (b + n)) * (2 * n + 1) + (c + n);
  };
  auto free_at = [&](int a, int b, int c) {
    const double x = a * h, y = b * h, z = c * h;
    for (const Obstacle& o : obs) {
      const double dx = x - o.x, dy = y - o.y, dz = z - o.z;
      if (dx * dx + dy * dy + dz * dz < d2) return false;
    }
    return true;
  };
  std::unordered_set<std::int64_t> seen;
  std::vector<std::array<int, 3>> stack = {{0, 0, 0}};  // the centre's cell counts as free (it may overlap slightly)
  seen.insert(key(0, 0, 0));
  long long cells = 0;
  const int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!stack.empty()) {
    const auto c = stack.back();
    stack.pop_back();
    ++cells;
    for (const auto& dv : dirs) {
      const int a = c[0] + dv[0], b = c[1] + dv[1], e = c[2] + dv[2];
      if (std::abs(a) > n || std::abs(b) > n || std::abs(e) > n) return -1;
      if (!seen.insert(key(a, b, e)).second) continue;
      if (free_at(a, b, e)) stack.push_back({a, b, e});
    }
  }
  return cells;
}

}  // namespace

Cage cage_of(const System& s, std::size_t i, const std::vector<int>& is_rattler, double half_width,
             long long min_cells) {
  const double d = s.contact.d;
  std::vector<Obstacle> obs;
  const double reach = half_width * std::sqrt(3.0) + d;
  for (std::size_t j = 0; j < s.p.size(); ++j) {
    if (j == i || is_rattler[j]) continue;
    double dx = s.p.x[j] - s.p.x[i], dy = s.p.y[j] - s.p.y[i];
    const double dz = s.p.z[j] - s.p.z[i];
    s.box.minimum_image(dx, dy);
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
  for (int level = 0; level < 8; ++level, h *= 0.5) {
    const long long cells = fill(obs, d * d, half_width, h);
    if (cells < 0) {
      c.open = true;
      c.h = h;
      return c;
    }
    const double v = double(cells) * h * h * h;
    c.rel_error = v_prev >= 0 && v > 0 ? std::abs(v - v_prev) / v : 1.0;
    c.free_volume = v;
    c.h = h;
    c.cells = cells;
    v_prev = v;
    if (cells >= min_cells && level > 0) {
      c.resolved = true;
      break;
    }
  }
  return c;
}

}  // namespace granref
