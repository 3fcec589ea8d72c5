// The tangential law with plain doubles (contact/tangential_history.hpp, what
// the engines call) against a transcription with Eigen fixed-size vectors,
// on the same batch of random contacts (docs/performance.md "Eigen in the
// contact law"). Also counts the contacts whose results differ in any bit.
// Run: ./build/release/validation/bench/bench_tangential
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "granref/contact/tangential_history.hpp"
#include "granref/core/random.hpp"

using namespace granref;
using Vec = Eigen::Vector3d;

namespace {

struct Contact {
  double n[3], dv[3], wsum[3], xi[3], v_n, f_n, m_eff;
};

// The same law as contact::tangential_history, written with Eigen vectors.
contact::TangentialResult tangential_eigen(const contact::TangentialParams& t, const Vec& n, const Vec& dv, double v_n,
                                           const Vec& wsum, double f_n, double m_eff, const Vec* xi_old, double dt) {
  contact::TangentialResult r;
  const Vec vt = dv - v_n * n - wsum.cross(n);
  Vec x = (xi_old ? *xi_old : Vec::Zero()) + vt * dt;
  const double trial2 = x.squaredNorm();
  x -= x.dot(n) * n;
  const double g = m_eff * t.gamma_t;
  Vec F = -(t.k_t * x + g * vt);
  const double Fm = F.norm();
  const double limit = t.mu * std::abs(f_n);
  double scale = 1.0;
  r.sliding = Fm > limit;
  if (r.sliding) {
    const double proj2 = x.squaredNorm();
    if (trial2 != 0.0) {
      scale = limit / Fm;
      const double c = g / t.k_t;
      x = scale * (x + c * vt) - c * vt;
      F *= scale;
    } else {
      scale = 0.0;
      F.setZero();
    }
    r.E_slide = 0.5 * t.k_t * (proj2 - x.squaredNorm());
  } else {
    r.E_slide = 0.0;
  }
  r.Fx = F.x(); r.Fy = F.y(); r.Fz = F.z();
  r.xi[0] = x.x(); r.xi[1] = x.y(); r.xi[2] = x.z();
  r.U_t = 0.5 * t.k_t * x.squaredNorm();
  r.P_t = scale * g * vt.squaredNorm();
  return r;
}

// 4096 contacts like the paper's pile's: unit normals, speeds ~1e-2, spins,
// histories ~1e-3 d, normal forces up to 2 (mu = 0.5, k_t = 2/7 k_n, gamma_t = 1):
// sticking and sliding mixed (the count is printed).
const std::vector<Contact>& batch() {
  static const std::vector<Contact> b = [] {
    Rng rng(1, 10500);
    std::vector<Contact> v(4096);
    for (auto& c : v) {
      double nn = 0.0;
      for (int q = 0; q < 3; ++q) { c.n[q] = rng.normal(); nn += c.n[q] * c.n[q]; }
      for (int q = 0; q < 3; ++q) {
        c.n[q] /= std::sqrt(nn);
        c.dv[q] = 1e-2 * rng.normal();
        c.wsum[q] = 1e-2 * rng.normal();
        c.xi[q] = 1e-3 * rng.normal();
      }
      c.v_n = c.dv[0] * c.n[0] + c.dv[1] * c.n[1] + c.dv[2] * c.n[2];
      c.f_n = rng.uniform(0.0, 2.0);
      c.m_eff = 0.5;
    }
    return v;
  }();
  return b;
}

const contact::TangentialParams kLaw{0.5, 1000.0 * 2.0 / 7.0, 1.0};

// Contact c through the Eigen transcription.
contact::TangentialResult eigen_of(const Contact& c) {
  const Vec n(c.n[0], c.n[1], c.n[2]), dv(c.dv[0], c.dv[1], c.dv[2]), w(c.wsum[0], c.wsum[1], c.wsum[2]),
      xi(c.xi[0], c.xi[1], c.xi[2]);
  return tangential_eigen(kLaw, n, dv, c.v_n, w, c.f_n, c.m_eff, &xi, 5e-3);
}

void BM_doubles(benchmark::State& state) {
  const auto& b = batch();
  for (auto _ : state)
    for (const auto& c : b) {
      auto r = contact::tangential_history(kLaw, c.n, c.dv, c.v_n, c.wsum, c.f_n, c.m_eff, c.xi, 5e-3);
      benchmark::DoNotOptimize(r);
    }
  state.SetItemsProcessed(state.iterations() * b.size());
}

void BM_eigen(benchmark::State& state) {
  const auto& b = batch();
  for (auto _ : state)
    for (const auto& c : b) {
      auto r = eigen_of(c);
      benchmark::DoNotOptimize(r);
    }
  state.SetItemsProcessed(state.iterations() * b.size());
}

BENCHMARK(BM_doubles);
BENCHMARK(BM_eigen);

// Contacts whose force, history or energies differ in any bit between the two.
int bitwise_differences() {
  int diff = 0, sliding = 0;
  for (const auto& c : batch()) {
    const auto a = contact::tangential_history(kLaw, c.n, c.dv, c.v_n, c.wsum, c.f_n, c.m_eff, c.xi, 5e-3);
    const auto e = eigen_of(c);
    sliding += a.sliding;
    diff += a.Fx != e.Fx || a.Fy != e.Fy || a.Fz != e.Fz || a.xi[0] != e.xi[0] || a.xi[1] != e.xi[1] ||
            a.xi[2] != e.xi[2] || a.U_t != e.U_t || a.P_t != e.P_t || a.E_slide != e.E_slide;
  }
  std::printf("contacts: %zu, sliding: %d, results differing in any bit: %d\n", batch().size(), sliding, diff);
  return diff;
}

}  // namespace

int main(int argc, char** argv) {
  bitwise_differences();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
}
