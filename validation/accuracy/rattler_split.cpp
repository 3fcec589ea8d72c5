// How the rattler/backbone split depends on its settings, and what the cages
// of the grains it calls backbone are (docs/validation.md "The rattler split
// at soft contacts"). For each replica start checkpoint (<id>.start.ckpt:
// the state at t_c, its rattlers as the replica classified them over the
// window W = rattler.window before t_c):
//  1. runs the replica's law on from t_c for 20 time units (V_d = 0, as the
//     replica), sampling the contacts every rattler.sample_every;
//  2. classifies over the last W = 5, 10, 20 of them at persistence p = 0.8,
//     0.9, 0.97: the number of rattlers, their share of the grains'
//     translational K at the end, and the Jaccard index with the checkpoint's
//     own set (W = 10, p = 0.9, before t_c);
//  3. measures at t_c (one step on), with the checkpoint's rattlers moving
//     (no walls), the cage of every grain: how many backbone grains touch
//     fewer than z_min non-rattlers at that instant, and how many have as
//     much room as a rattler (a free volume at least the rattlers' lower
//     quartile and 1e-8 d^3; observe/cages.hpp: a centre in an overlap is first pushed
//     out, so every grain has a cage, and a held grain's is a cell or two):
//     caged grains the persistence rule would call backbone.
//   ./build/release/validation/accuracy/rattler_split START.ckpt...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "granref/engine/engine.hpp"
#include "granref/integrate/integrator.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/observe/cages.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/observe/rattlers.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/protocol/state.hpp"

using namespace granref;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::size_t(q * double(v.size() - 1) + 0.5)];
}

void one(const std::string& path) {
  Checkpoint c = load_checkpoint(path);  // as every command that runs a state (the contact model completed)
  System& s = c.system;
  const Params& P = c.params;
  const std::size_t n = s.n_grains;
  std::vector<int> own(s.p.size(), 0);
  for (int i : c.protocol.at("rattlers").get<std::vector<int>>()) own[std::size_t(i)] = 1;
  const int z_min = rattler_min_contacts(P);
  auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
  auto integ = make_integrator(parse_method(P.integrate.method), StepConfig{P.integrate.dt, P.integrate.max_overlap},
                               P.integrate.tolerance);
  integ->assume_forces_current();

  // 3. at t_c (one step after: the engine builds its pair list in a step), the backbone grains that touch
  // fewer than z_min non-rattlers, and their cages
  integ->step(s, *engine);
  const auto now = engine->contact_pairs(s.p);
  std::vector<int> z(s.p.size(), 0);
  for (const auto& [i, j] : now) {
    if (!own[std::size_t(j)]) ++z[std::size_t(i)];
    if (!own[std::size_t(i)]) ++z[std::size_t(j)];
  }
  std::vector<double> rattler_vf, backbone_vf, vf(n, 0.0);
  int n_leaning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    n_leaning += !own[i] && z[i] < z_min;
    const Cage cg = cage_of(s, i, own);
    if (cg.open) continue;
    vf[i] = cg.free_volume;
    (own[i] ? rattler_vf : backbone_vf).push_back(cg.free_volume);
  }
  // backbone grains with as much room as the rattlers' lower quartile: caged grains the rule calls backbone
  // (and above 1e-8 d^3, a thousand of the finest grid's cells: a held grain's cage is one or two of them)
  const double q25 = quantile(rattler_vf, 0.25), roomy_from = std::max(q25, 1e-8);
  std::vector<int> is_roomy(s.p.size(), 0);
  for (std::size_t i = 0; i < n; ++i) is_roomy[i] = !own[i] && vf[i] >= roomy_from;
  const long roomy = std::count(is_roomy.begin(), is_roomy.end(), 1);

  // 1. 20 time units on, the contacts sampled
  const double t_run = 20.0;
  const long long steps = std::llround(t_run / P.integrate.dt);
  const long long every = std::max(1LL, std::llround(P.rattler.sample_every / P.integrate.dt));
  std::vector<std::vector<std::pair<int, int>>> samples;
  for (long long k = 2; k <= steps; ++k) {
    integ->step(s, *engine);
    if (k % every == 0) samples.push_back(engine->contact_pairs(s.p));
  }
  const double K_all = kinetic_energy_grains(s);
  std::vector<int> not_own(s.p.size(), 0);
  for (std::size_t i = 0; i < n; ++i) not_own[i] = !own[i];
  const double K_backbone = kinetic_energy_of(s, not_own, GrainSet::rattlers);
  const double K_roomy = kinetic_energy_of(s, is_roomy, GrainSet::rattlers);

  const std::string id = path.substr(path.find_last_of('/') + 1);
  std::printf("%s: k_n = %g, mu = %g; own set (W = %g, p = %g, before t_c): %d rattlers; %d backbone grains touch < %d "
              "non-rattlers at t_c\n", id.c_str(), P.contact.k_n, P.contact.mu, P.rattler.window, P.rattler.persistence,
              int(std::count(own.begin(), own.begin() + long(n), 1)), n_leaning, z_min);
  std::printf("  free volume (d^3), median [q25, q75]: rattlers %.3g [%.3g, %.3g] (%zu closed); backbone grains "
              "%.3g [%.3g, %.3g], max %.3g (%zu closed), %ld of them with at least %.3g (the rattlers' q25, or 1e-8)\n",
              quantile(rattler_vf, 0.5), q25, quantile(rattler_vf, 0.75), rattler_vf.size(), quantile(backbone_vf, 0.5),
              quantile(backbone_vf, 0.25), quantile(backbone_vf, 0.75), quantile(backbone_vf, 1.0), backbone_vf.size(),
              roomy, roomy_from);
  std::printf("  at tau = Delta + 20: the backbone holds %.1f%% of K, those %ld roomy backbone grains %.1f%% of the "
              "backbone's\n", 100.0 * K_backbone / K_all, roomy, 100.0 * K_roomy / K_backbone);
  // 2. the split over the last W at persistence p
  for (double W : {5.0, 10.0, 20.0}) {
    const std::size_t m = std::min(samples.size(), std::size_t(std::llround(W / P.rattler.sample_every)));
    PersistentContacts window;
    for (std::size_t k = samples.size() - m; k < samples.size(); ++k) window.add_sample(samples[k]);
    for (double p : {0.8, 0.9, 0.97}) {
      const auto r = classify_rattlers(s.p.body, window.persistent(p), z_min);
      const double K_r = kinetic_energy_of(s, r, GrainSet::rattlers);
      const RattlerStats st = compare_classifications(own, r, n);
      std::printf("  W = %4.0f, p = %.2f: %4d rattlers (%.1f%%), %5.1f%% of K at tau = Delta + 20, Jaccard with own %.3f\n",
                  W, p, st.n_rattlers, 100.0 * st.fraction, 100.0 * K_r / K_all, st.jaccard);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: rattler_split START.ckpt...\n");
    return 2;
  }
  for (int k = 1; k < argc; ++k) {
    try {
      one(argv[k]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[k], e.what());
      return 1;
    }
  }
  return 0;
}
