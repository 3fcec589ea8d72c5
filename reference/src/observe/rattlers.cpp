#include "granref/observe/rattlers.hpp"

#include <algorithm>
#include <cmath>

namespace granref {

void PersistentContacts::add_sample(const std::vector<std::pair<int, int>>& contacts) {
  for (const auto& [i, j] : contacts) ++counts_[(std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(j)];
  ++n_samples_;
}

std::vector<std::pair<int, int>> PersistentContacts::persistent(double persistence) const {
  std::vector<std::pair<int, int>> out;
  // count >= persistence * n, in integers: no rounding at the threshold itself
  // (0.9 of 10 samples is 9, not 8.999...).
  const long long need = std::llround(std::ceil(persistence * n_samples_ - 1e-9));
  for (const auto& [key, count] : counts_)
    if (count >= need) out.emplace_back(int(key >> 32), int(key & 0xffffffffu));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<std::uint64_t, int>> PersistentContacts::counts() const {
  std::vector<std::pair<std::uint64_t, int>> out(counts_.begin(), counts_.end());
  std::sort(out.begin(), out.end());
  return out;
}

void PersistentContacts::restore(const std::vector<std::pair<std::uint64_t, int>>& counts, int n_samples) {
  counts_.clear();
  counts_.insert(counts.begin(), counts.end());
  n_samples_ = n_samples;
}

std::vector<int> classify_rattlers(const std::vector<Body>& body, const std::vector<std::pair<int, int>>& persistent,
                                   int min_contacts) {
  const std::size_t n = body.size();
  std::vector<std::vector<int>> neighbours(n);
  for (const auto& [i, j] : persistent) {
    neighbours[i].push_back(j);
    neighbours[j].push_back(i);
  }
  std::vector<int> degree(n), removed(n, 0), queue;
  for (std::size_t i = 0; i < n; ++i) {
    degree[i] = int(neighbours[i].size());
    if (body[i] == Body::grain && degree[i] < min_contacts) {
      removed[i] = 1;
      queue.push_back(int(i));
    }
  }
  // Cascade: a removed grain no longer supports its neighbours.
  while (!queue.empty()) {
    const int i = queue.back();
    queue.pop_back();
    for (int j : neighbours[i]) {
      if (removed[j]) continue;
      if (--degree[j] < min_contacts && body[j] == Body::grain) {
        removed[j] = 1;
        queue.push_back(j);
      }
    }
  }
  return removed;
}

RattlerStats compare_classifications(const std::vector<int>& prev, const std::vector<int>& cur, std::size_t n_grains) {
  RattlerStats r;
  int both = 0, either = 0;
  for (std::size_t i = 0; i < n_grains; ++i) {
    const bool a = i < prev.size() && prev[i], b = i < cur.size() && cur[i];
    r.n_rattlers += b;
    r.n_changed += a != b;
    both += a && b;
    either += a || b;
  }
  r.fraction = n_grains ? double(r.n_rattlers) / double(n_grains) : 0.0;
  r.jaccard = either ? double(both) / double(either) : 1.0;
  return r;
}

void rescale_rattlers(System& s, const std::vector<int>& is_rattler, double Q) {
  for (std::size_t i = 0; i < s.n_grains; ++i)
    if (is_rattler[i]) {
      s.p.vx[i] *= Q;
      s.p.vy[i] *= Q;
      s.p.vz[i] *= Q;
      // spins too (zero without friction): a rattler's whole kinetic energy scales by Q^2
      s.p.wx[i] *= Q;
      s.p.wy[i] *= Q;
      s.p.wz[i] *= Q;
    }
}

double kinetic_energy_of(const System& s, const std::vector<int>& is_rattler, GrainSet which) {
  const int flag = int(which);
  double k = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i)
    if (is_rattler[i] == flag) k += s.p.vx[i] * s.p.vx[i] + s.p.vy[i] * s.p.vy[i] + s.p.vz[i] * s.p.vz[i];
  return 0.5 * s.m * k;
}

double rotational_energy_of(const System& s, const std::vector<int>& is_rattler, GrainSet which) {
  const int flag = int(which);
  double k = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i)
    if (is_rattler[i] == flag) k += s.p.wx[i] * s.p.wx[i] + s.p.wy[i] * s.p.wy[i] + s.p.wz[i] * s.p.wz[i];
  return 0.5 * sphere_inertia(s.m, s.contact.d) * k;
}

double backbone_elastic_energy(const System& s, const std::vector<std::pair<int, int>>& contacts,
                               const std::vector<int>& is_rattler) {
  const Particles& p = s.p;
  const double d = s.contact.d, k_n = s.contact.k_n;
  double U = 0.0;
  for (const auto& [i, j] : contacts) {
    if (is_rattler[i] || is_rattler[j]) continue;
    double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    s.box.minimum_image(dx, dy, dz);
    const double delta = d - std::sqrt(dx * dx + dy * dy + dz * dz);
    if (delta > 0) U += 0.5 * k_n * delta * delta;
  }
  // With friction, the backbone contacts' tangential springs too (k_t |xi|^2 / 2).
  const double k_t = s.contact.tangential.k_t;
  for (std::size_t k = 0; k < s.history.size(); ++k) {
    const std::size_t i = std::size_t(s.history.pair[k] >> 32), j = std::size_t(s.history.pair[k] & 0xffffffffu);
    if (is_rattler[i] || is_rattler[j]) continue;
    const double* xi = &s.history.xi[3 * k];
    U += 0.5 * k_t * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
  }
  return U;
}

}  // namespace granref
