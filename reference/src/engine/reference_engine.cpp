#include "granref/engine/reference_engine.hpp"

#include <algorithm>
#include <cmath>

#include "granref/contact/spring_dashpot.hpp"

namespace granref {

// For every pair i < j of interacting particles: separation by the minimum
// image in x and y (positions are unwrapped), and if the spheres overlap, the
// contact law applied along the line of centres.
ForceSummary ReferenceEngine::compute_forces(Particles& p) {
  const std::size_t n = p.size();
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  ForceSummary sum;
  const double d = table_.d;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!table_.interacts_of(p.body[i], p.body[j])) continue;
      double dx = p.x[j] - p.x[i];
      double dy = p.y[j] - p.y[i];
      const double dz = p.z[j] - p.z[i];
      dx -= box_.Lx * std::round(dx / box_.Lx);
      dy -= box_.Ly * std::round(dy / box_.Ly);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= d * d) continue;
      const double r = std::sqrt(r2);
      const double delta = d - r;
      sum.n_contacts += 1;
      sum.max_overlap = std::max(sum.max_overlap, delta);
      if (r == 0.0) continue;  // coincident centres: no normal; max_overlap = d trips the guard
      const double nx = dx / r, ny = dy / r, nz = dz / r;
      const double v_n = (p.vx[j] - p.vx[i]) * nx + (p.vy[j] - p.vy[i]) * ny + (p.vz[j] - p.vz[i]) * nz;
      const auto c = table_.evaluate(delta, v_n, table_.eta_of(p.body[i], p.body[j]));
      p.fx[j] += c.f_n * nx; p.fy[j] += c.f_n * ny; p.fz[j] += c.f_n * nz;
      p.fx[i] -= c.f_n * nx; p.fy[i] -= c.f_n * ny; p.fz[i] -= c.f_n * nz;
      sum.U_elastic += c.U;
      sum.P_dissipation += c.P;
    }
  }
  return sum;
}

std::vector<std::pair<int, int>> ReferenceEngine::contact_pairs(const Particles& p) {
  std::vector<std::pair<int, int>> out;
  const double d = table_.d;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (!table_.interacts_of(p.body[i], p.body[j])) continue;
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      const double dz = p.z[j] - p.z[i];
      dx -= box_.Lx * std::round(dx / box_.Lx);
      dy -= box_.Ly * std::round(dy / box_.Ly);
      if (dx * dx + dy * dy + dz * dz < d * d) out.emplace_back(int(i), int(j));
    }
  return out;
}

}  // namespace granref
