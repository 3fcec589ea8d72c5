// The command-line tools as library calls (validate/tools.hpp): bench gives
// every checkpoint the same particle-steps, tile re-derives the parameters and
// forces of the larger state, export-lammps drops histories and writes the
// state it exports.
#include <catch2/catch.hpp>

#include <filesystem>

#include "granref/protocol/state.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/validate/tools.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;
namespace fs = std::filesystem;

namespace {
// A prepared small cell, with friction, a few steps into its drive (so that it holds contact histories).
std::string prepared_checkpoint(const fs::path& dir) {
  Params P = test::small_cell(120);
  P.contact.mu = 0.5;
  System s = test::prepared<CellListEngine>(P);
  CellListEngine engine(engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  evaluate_forces(s, engine);
  for (int k = 0; k < 20; ++k) velocity_verlet_step(s, engine, cfg);
  fs::create_directories(dir);
  const std::string path = (dir / "cell.ckpt").string();
  write_checkpoint(path, s, P, {{"kind", "test"}});
  return path;
}
}  // namespace

TEST_CASE("tools: tile, bench and export on a checkpoint", "[tools]") {
  const fs::path dir = test::scratch_dir("tools");
  fs::remove_all(dir);
  const std::string cell = prepared_checkpoint(dir);
  const Checkpoint c = load_checkpoint(cell);
  REQUIRE(!c.system.history.empty());

  // tile refuses a state with histories (a copy would share them): tile a frictionless copy.
  Checkpoint f = c;
  f.params.contact.mu = 0.0;
  f.system.history.clear();
  f.system.contact = contact_model_for(f.params);
  const std::string frictionless = (dir / "frictionless.ckpt").string();
  write_checkpoint(frictionless, f.system, f.params, {{"kind", "test"}});
  const TiledState t = tile_checkpoint(frictionless, 2, 1);
  CHECK(t.params.scene.N == 2 * f.params.scene.N);
  CHECK(t.params.scene.Lx == 2 * f.params.scene.Lx);
  CHECK(t.system.p.size() == 2 * f.system.p.size());
  // The tiled top plate is twice as heavy (one m per plate grain), and the contact table knows it:
  // m_eff = m M / (m + M) with m = 1.
  const double M = 2 * f.params.scene.top_plate_mass;
  CHECK(t.params.scene.top_plate_mass == M);
  CHECK(t.system.contact.m_eff_of(Body::grain, Body::top_plate) == Approx(M / (1 + M)).epsilon(1e-15));
  CHECK(t.system.last.n_contacts > 0);  // forces evaluated on the tiled state
  CHECK_THROWS_AS(tile_checkpoint(frictionless, 100000, 100000), CaseError);  // scene.N beyond its range

  const std::string tiled = (dir / "tiled.ckpt").string();
  write_checkpoint(tiled, t.system, t.params, {{"kind", "tile"}});
  const auto b = bench_checkpoints({frictionless, tiled}, "cell_list", 40, 1, 0.0, 2);
  REQUIRE(b.size() == 2);
  // The same particle-steps for both: the state twice as large runs half the steps.
  CHECK(b[0]["steps"] == 40);
  CHECK(b[1]["steps"] == 20);
  // Each row is its own checkpoint's: its particle count, and a cost per
  // particle-step that is its seconds over its own particle-steps.
  CHECK(b[0]["particles"] == f.system.p.size());
  CHECK(b[1]["particles"] == t.system.p.size());
  for (const auto& row : b) {
    const double per = row["seconds"].get<double>() / (row["steps"].get<double>() * row["particles"].get<double>());
    CHECK(row["seconds_per_particle_step"].get<double>() == Approx(per).epsilon(1e-12));
    CHECK(row["seconds"].get<double>() > 0.0);
  }
  CHECK_THROWS_AS(bench_checkpoints({}, "cell_list", 40, 1, 0.0, 1), std::invalid_argument);

  const ExportedState e = export_lammps_state(Params{}, cell, (dir / "deck").string(), 10, 5, 0.0);
  CHECK(e.histories_dropped == c.system.history.size());
  CHECK(fs::exists(e.deck.deck));
  CHECK(fs::exists(e.deck.data));
  const Checkpoint exported = load_checkpoint(e.start_checkpoint);
  CHECK(exported.system.history.empty());           // the state LAMMPS gets: no shear history
  CHECK(exported.params.contact.mu == 0.5);         // the checkpoint's physics, not the default case's
  CHECK(exported.system.p.x == c.system.p.x);       // same positions
}
