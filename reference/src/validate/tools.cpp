#include "granref/protocol/state.hpp"
#include "granref/validate/tools.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/io/lammps_data.hpp"
#include "granref/validate/lammps_state.hpp"
#include "granref/scene/agitate.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/scene/tile.hpp"

namespace granref {

std::vector<nlohmann::json> bench_checkpoints(const std::vector<std::string>& checkpoints, const std::string& engine_kind,
                                              long long steps, int threads, double skin, int rounds) {
  if (checkpoints.empty() || steps < 1 || rounds < 1 || threads < 1)
    throw std::invalid_argument("bench: needs a checkpoint, steps >= 1, rounds >= 1, threads >= 1");
  struct Job {
    Checkpoint c;
    std::unique_ptr<Engine> engine;
    double skin = 0.0;
    long long steps = 0, done = 0;
    double wall = 0.0;
  };
  std::vector<Job> jobs;
  for (const auto& path : checkpoints) {
    Job j{load_checkpoint(path), nullptr};
    auto config = engine_config_for(j.c.system, j.c.params.integrate);
    config.threads = threads;
    if (skin > 0.0) config.skin = skin;
    j.skin = config.skin;
    j.engine = make_engine(engine_kind, config);
    jobs.push_back(std::move(j));
  }
  const double work = double(steps) * double(jobs[0].c.system.p.size());
  for (auto& j : jobs) j.steps = std::max(1LL, std::llround(work / double(j.c.system.p.size())));
  for (int r = 0; r < rounds; ++r)
    for (auto& j : jobs) {
      const long long until = j.steps * (r + 1) / rounds;
      const StepConfig cfg{j.c.params.integrate.dt, j.c.params.integrate.max_overlap};
      const auto t0 = std::chrono::steady_clock::now();
      for (; j.done < until; ++j.done) velocity_verlet_step(j.c.system, *j.engine, cfg);
      j.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  std::vector<nlohmann::json> out;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const auto& j = jobs[k];
    const double n = double(j.c.system.p.size());
    nlohmann::json r = {{"checkpoint", checkpoints[k]}, {"engine", engine_kind}, {"threads", threads},
                        {"steps", j.steps}, {"rounds", rounds}, {"particles", j.c.system.p.size()},
                        {"skin", j.skin}, {"seconds", j.wall},
                        {"seconds_per_particle_step", j.wall / (double(j.steps) * n)},
                        {"contacts", j.c.system.last.n_contacts}};
    if (const auto* cl = dynamic_cast<const CellListEngine*>(j.engine.get()))
      r.update({{"list_builds", cl->n_builds()}, {"candidates", cl->n_candidates()}});
    out.push_back(r);
  }
  return out;
}

TiledState tile_checkpoint(const std::string& checkpoint, int nx, int ny) {
  const Checkpoint c = load_checkpoint(checkpoint);
  TiledState t;
  try {
    t.params = parse_case(params_to_toml(tile_params(c.params, nx, ny)),
                          checkpoint + " tiled " + std::to_string(nx) + " x " + std::to_string(ny));
  } catch (const std::invalid_argument& e) {  // a tiling beyond the int range of N
    throw CaseError(e.what());
  }
  t.system = tile_system(c.system, nx, ny);
  t.system.contact = contact_model_for(t.params);
  auto engine = make_engine(t.params.integrate.engine, engine_config_for(t.system, t.params.integrate));
  evaluate_forces(t.system, *engine);
  reset_ledger(t.system);
  return t;
}

ExportedState export_lammps_state(const Params& P0, const std::string& from, const std::string& dir, long long steps,
                                  long long dump_every, double agitate) {
  namespace fs = std::filesystem;
  Params P = P0;
  System s;
  if (!from.empty()) {
    Checkpoint c = load_checkpoint(from);
    P = c.params;
    s = std::move(c.system);
  } else {
    s = prepared_stick_slip(P, P.integrate.engine);
  }
  if (agitate > 0.0) agitate_grains(s, P.scene.seed, rng_stream::export_agitation, agitate, 2.0 * agitate / P.scene.d);
  ExportedState e;
  e.histories_dropped = s.history.size();
  s.history.clear();
  {
    auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
    evaluate_forces(s, *engine);
  }
  fs::create_directories(dir);
  e.start_checkpoint = (fs::path(dir) / "start.ckpt").string();
  write_checkpoint(e.start_checkpoint, s, P, protocol_record(CheckpointKind::exported));
  e.deck = export_lammps(s, P, dir, steps, dump_every);
  return e;
}

ImportedState import_lammps_checkpoint(const std::string& data, const Params& P0, const ImportRoles& roles,
                                       const std::string& law_source, const std::string& checkpoint) {
  ImportedState st = state_from_lammps(read_lammps_data(data), P0, roles, law_source);
  System& s = st.system;
  auto engine = make_engine(st.params.integrate.engine, engine_config_for(s, st.params.integrate));
  evaluate_forces(s, *engine);
  reset_ledger(s);
  write_checkpoint(checkpoint, s, st.params, protocol_record(CheckpointKind::imported, {{"source", data}}));
  return st;
}

}  // namespace granref
