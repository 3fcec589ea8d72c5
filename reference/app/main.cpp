// granref: the command-line program. Thin: parse, call protocol/, report.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "granref/analysis/campaign_analysis.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/output.hpp"
#include "granref/validate/forces.hpp"
#include "granref/io/resources.hpp"
#include "granref/validate/validate.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/protocol/campaign.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/protocol/replica.hpp"
#include "granref/validate/tools.hpp"
#include "granref/protocol/toy.hpp"

namespace {

bool stderr_is_tty() { return ::isatty(STDERR_FILENO); }

granref::Progress progress_printer() {
  const bool tty = stderr_is_tty();
  return [tty](const char* phase, double t, double t_max) {
    if (tty) std::cerr << fmt::format("\r[{}] t = {:.0f} / {:.0f}   ", phase, t, t_max) << std::flush;
  };
}

int report_drive(const granref::DriveReport& rep) {
  if (stderr_is_tty()) std::cerr << "\n";
  std::cout << fmt::format("prepared: t = {:.1f}, gap = {:.3f} d, K per grain = {:.3g}\n", rep.prepare.t,
                           rep.prepare.gap, rep.prepare.K_per_grain);
  std::cout << fmt::format("driven: t = {:.2f} ({} steps), {:.3g} s wall, {:.3g} us per particle-step\n", rep.t_end,
                           rep.steps, rep.wall_seconds, 1e6 * rep.seconds_per_particle_step);
  if (rep.slips.empty()) std::cout << "no slip ended during the run\n";
  for (const auto& s : rep.slips)
    std::cout << fmt::format("slip {}: start t = {:.3f}, end t_s = {:.3f}, duration {:.3f}, size S = {:.4g} d, "
                             "stress drop {:.4g}\n", s.index, s.t_start, s.t_s, s.duration, s.S, s.stress_drop);
  if (rep.ongoing) std::cout << fmt::format("a slip started at t = {:.3f} was still under way\n", rep.ongoing->t_start);
  for (const auto& f : rep.files) std::cout << "wrote " << f << "\n";
  if (!rep.error.empty()) {
    std::cerr << "granref: " << rep.error << "\n";
    return 3;
  }
  return 0;
}

int cmd_resume(const std::string& ckpt, const std::string& out_dir) {
  return report_drive(granref::resume_driven(ckpt, progress_printer(), out_dir));
}

struct ReplicaFlags {
  std::string checkpoint, case_path, out_dir, prefix;
  double delta = NAN, Q = NAN, tau_max = NAN;
  int bins_per_decade = 0;
  bool snapshots = false;
};

// The case file's parameters, or the built-in defaults for an empty path.
// (Not a ?: between a temporary Params{} and load_case(): GCC 12 warned,
// falsely, that the temporary's vectors might be used uninitialised.)
granref::Params case_or_default(const std::string& path) {
  if (path.empty()) return granref::Params{};
  return granref::load_case(path);
}

int cmd_replica(const ReplicaFlags& f) {
  granref::Params P;
  try {
    P = case_or_default(f.case_path);
    if (!f.out_dir.empty()) P.output.dir = f.out_dir;
    P.output.prefix = f.prefix.empty() ? "replica" : f.prefix;
    if (!std::isnan(f.delta)) P.replica.delta = f.delta;
    if (!std::isnan(f.Q)) P.replica.Q = f.Q;
    if (!std::isnan(f.tau_max)) P.replica.tau_max = f.tau_max;
    if (f.bins_per_decade > 0) P.replica.bins_per_decade = f.bins_per_decade;
    if (f.snapshots) P.replica.snapshots = true;
    const bool tty = stderr_is_tty();
    const auto rep = granref::run_replica(f.checkpoint, P, [tty](double tau, double tau_max) {
      if (tty) std::cerr << fmt::format("\r[replica] tau = {:.0f} / {:.0f}   ", tau, tau_max) << std::flush;
    });
    if (tty) std::cerr << "\n";
    std::cout << fmt::format("replica of slip {} (t_s = {:.3f}): t_c = t_s + {}, Q = {}; {} rattlers at t_c ({:.1f}%); "
                             "tau_end = {:.4g}, K = {:.4g} -> {:.4g}; {:.3g} s wall ({:.3g} s per decade of tau)\n",
                             rep.slip.index, rep.t_s, rep.delta, rep.Q, rep.at_start.n_rattlers,
                             100 * rep.at_start.fraction, rep.tau_end, rep.K_after_rescale, rep.K_end,
                             rep.wall_seconds, rep.wall_seconds_per_decade);
    for (const auto& file : rep.files) std::cout << "wrote " << file << "\n";
    if (!rep.error.empty()) {
      std::cerr << "granref: " << rep.error << "\n";
      return 3;
    }
    return 0;
  } catch (const granref::CaseError& e) {
    std::cerr << "granref: bad replica settings: " << e.what() << "\n";
    return 2;
  }
}

int cmd_campaign(const std::string& case_path, const std::string& out_dir, int workers) {
  granref::Params P;
  try {
    P = case_or_default(case_path);
    if (!out_dir.empty()) P.output.dir = out_dir;
    if (workers > 0) P.campaign.workers = workers;
    granref::validate(P, case_path.empty() ? "built-in default case" : case_path);
    granref::validate_replica(P, case_path.empty() ? "built-in default case" : case_path);
    const auto rep = granref::run_campaign(P, &std::cout);
    std::cout << fmt::format("campaign: {} slips, {} replicas ({} run now, {} already done, {} failed) in {:.1f} s; "
                             "manifest {}\n", rep.slips_found, rep.replicas_total, rep.replicas_run,
                             rep.replicas_skipped, rep.replicas_failed, rep.wall_seconds, rep.manifest);
    return rep.replicas_failed ? 3 : 0;
  } catch (const granref::CaseError& e) {
    std::cerr << "granref: bad case file: " << e.what() << "\n";
    return 2;
  }
}

int cmd_analyze(const std::string& dir, const granref::analysis::AnalyzeOptions& opt, bool plots) {
  std::string table;
  nlohmann::json summary;
  try {
    summary = granref::analysis::analyze_campaign(dir, opt, &table);
  } catch (const std::exception& e) {
    std::cerr << "granref: cannot analyze " << dir << ": " << e.what() << "\n";
    return 2;
  }
  std::cout << table;
  const std::string path = (std::filesystem::path(dir) / "analysis.json").string();
  granref::write_json_atomic(path, summary);
  std::cout << "wrote " << path << std::endl;
  if (!plots) return 0;
  // The figures: a Python + matplotlib script (io/resources.hpp says where it
  // is looked for; Debian's /usr/bin/python3 has matplotlib).
  std::string script;
  try {
    script = granref::plot_script("plot_campaign.py", GRANREF_SOURCE_DIR);
  } catch (const std::exception& e) {
    std::cerr << "granref: no figures: " << e.what() << "; analysis.json is written\n";
    return 4;
  }
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir + "'";
  std::cout << "figures by " << script << std::endl;
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "granref: the figures failed (" << cmd << "); analysis.json is written\n";
    return 4;
  }
  return 0;
}

int cmd_toy(const granref::ToySpec& spec, const std::string& out_dir, int seeds) {
  try {
    const auto r = granref::run_toy(spec);
    const auto f = granref::fit_toy(r, granref::toy_fit_start(r));  // fit bias below 2% (toy.hpp)
    const std::string dir = out_dir.empty() ? "granref-toy" : out_dir;
    granref::write_toy_outputs(r, f, dir);
    std::cout << fmt::format("toy ({}D{}, gap {}, e {}, eps {}): {} collisions; psi = {:.3f} (2/(1+2 eps) = {:.3f}; "
                             "fit s.e. {:.3f} on this one trajectory, not its uncertainty: the spread between "
                             "trajectories is larger, see --seeds); collision rate ~ K^{:.3f}; loss per collision "
                             "~ K^{:.3f}\n",
                             spec.dimension, spec.soft ? " soft cage" : "", spec.gap, spec.e, spec.eps,
                             r.collisions.size(), f.psi, 2.0 / (1.0 + 2.0 * spec.eps), f.se_psi, f.rate_vs_K.c1,
                             f.loss_vs_K.c1);
    if (seeds >= 2) {
      const auto e = granref::toy_ensemble(spec, seeds);
      std::string each;
      for (double p : e.psi) each += fmt::format("{}{:.3f}", each.empty() ? "" : ", ", p);
      std::cout << fmt::format("psi over {} seeds ({}..{}): {:.3f} +- {:.3f} (95% Student-t interval of the mean; "
                               "per seed {})\n",
                               seeds, spec.seed, spec.seed + std::uint64_t(seeds) - 1, e.mean, e.half_width_95, each);
    }
    std::cout << "wrote " << dir << "/toy.bins.tsv, toy.collisions.tsv, toy.json\n";
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "granref: bad toy settings: " << e.what() << "\n";
    return 2;
  }
}

// export-lammps: the prepared scene of a case (or a checkpoint's state) as a
// LAMMPS deck + data file, and the same state as DIR/start.ckpt for `granref bench`.
int cmd_export_lammps(const std::string& case_path, const std::string& from, const std::string& dir, long long steps,
                      long long dump_every, double agitate) {
  try {
    const granref::Params P = case_or_default(case_path);
    if (from.empty()) std::cerr << "preparing the packing (as granref run does)...\n";
    const auto e = granref::export_lammps_state(P, from, dir, steps, dump_every, agitate);
    if (e.histories_dropped)
      std::cerr << "export-lammps: " << e.histories_dropped << " contact histories dropped (LAMMPS cannot read them); "
                << "start.ckpt is the state LAMMPS gets\n";
    std::cout << fmt::format("wrote {}, {} (gran/hooke gamma_n = {}) and {}; run: cd {} && lmp -in in.granref\n",
                             e.deck.deck, e.deck.data, e.deck.gamma_n, e.start_checkpoint, dir);
    return 0;
  } catch (const granref::CaseError& e) {
    std::cerr << "granref: bad case file: " << e.what() << "\n";
    return 2;
  }
}

int cmd_bench(const std::vector<std::string>& ckpts, const std::string& engine_kind, long long steps, int threads,
              double skin, int rounds) {
  for (const auto& r : granref::bench_checkpoints(ckpts, engine_kind, steps, threads, skin, rounds))
    std::cout << r.dump() << "\n";
  return 0;
}

int cmd_tile(const std::string& from, const std::string& out, int nx, int ny) {
  granref::TiledState t;
  try {
    t = granref::tile_checkpoint(from, nx, ny);
  } catch (const granref::CaseError& e) {
    std::cerr << "granref: bad tiling: " << e.what() << "\n";
    return 2;
  }
  granref::write_checkpoint(out, t.system, t.params, {{"kind", "tile"}, {"from", from}, {"nx", nx}, {"ny", ny}});
  std::cout << fmt::format("wrote {}: {} grains, {} particles, box {} x {}\n", out, t.params.scene.N, t.system.p.size(),
                           t.params.scene.Lx, t.params.scene.Ly);
  return 0;
}

int cmd_run(const std::string& case_path, const std::string& out_dir) {
  granref::Params P;
  try {
    P = case_or_default(case_path);
    if (!out_dir.empty()) P.output.dir = out_dir;
    granref::validate(P, case_path.empty() ? "built-in default case" : case_path);
  } catch (const granref::CaseError& e) {
    std::cerr << "granref: bad case file: " << e.what() << "\n";
    return 2;
  }
  return report_drive(granref::run_driven(P, progress_printer()));
}

}  // namespace

int cmd_validate(const std::string& code, const std::string& bin, const std::vector<std::string>& only,
                 const std::string& out, bool list, const std::string& state) {
  if (list) {
    for (const auto& c : granref::validation::cases()) std::cout << fmt::format("{:<26} {}\n", c.name, c.what);
    for (const auto& c : granref::validation::state_cases()) std::cout << fmt::format("{:<26} {}\n", c.name, c.what);
    return 0;
  }
  const auto rep = granref::validation::run_validation(
      code, bin, only, out, [](const std::string& line) { std::cerr << line << "\n"; }, state);
  std::cout << granref::validation::table(rep.results) << "wrote " << rep.json_path << "\n";
  return rep.pass ? 0 : 1;
}

int main(int argc, char** argv) {
  CLI::App app{"granref: reference DEM engine and verification suite for rattler aging in sheared granular packings"};
  app.require_subcommand(1);
  std::string case_path, out_dir;
  auto* run = app.add_subcommand("run", "prepare the stick-slip scene and drive it; an absent CASE is the built-in default");
  run->add_option("case", case_path, "TOML case file (empty file or none: the paper's scene)")->check(CLI::ExistingFile);
  run->add_option("-o,--out", out_dir, "output folder (overrides output.dir)");
  std::string ckpt;
  auto* resume = app.add_subcommand("resume", "continue a driven run from one of its checkpoints (<prefix>.latest.ckpt)");
  resume->add_option("checkpoint", ckpt, "checkpoint file")->required()->check(CLI::ExistingFile);
  resume->add_option("-o,--out", out_dir, "output folder holding the run's .partial files (default: the stored one)");
  ReplicaFlags rf;
  auto* replica = app.add_subcommand("replica", "evolve a copy of a slip's end state with the spring end frozen (V_d = 0)");
  replica->add_option("checkpoint", rf.checkpoint, "<prefix>.slip-NNNN.ckpt of a driven run, a replica's start.ckpt, or its latest.ckpt (resumes it with its own settings)")
      ->required()->check(CLI::ExistingFile);
  replica->add_option("case", rf.case_path, "TOML case file for the [replica] and [rattler] settings")->check(CLI::ExistingFile);
  replica->add_option("--delta", rf.delta, "t_c = t_s + delta (overrides replica.delta)");
  replica->add_option("--Q", rf.Q, "rattler velocity factor at t_c (overrides replica.Q)");
  replica->add_option("--tau-max", rf.tau_max, "end, in tau = t - t_s (overrides replica.tau_max)");
  replica->add_option("--bins-per-decade", rf.bins_per_decade, "log bins of tau per decade");
  replica->add_flag("--snapshots", rf.snapshots, "VTU/PVD and LAMMPS dump at t_c and every decade of tau");
  replica->add_option("-o,--out", rf.out_dir, "output folder (overrides output.dir)");
  replica->add_option("--prefix", rf.prefix, "file stem (default: replica)");
  int workers = 0;
  auto* campaign = app.add_subcommand("campaign", "driven run, then every replica of the case's [[campaign.set]], "
                                                  "in parallel; resumable (re-run the same command)");
  campaign->add_option("case", case_path, "TOML case file (none: the built-in default)")->check(CLI::ExistingFile);
  campaign->add_option("-o,--out", out_dir, "results folder (overrides output.dir)");
  campaign->add_option("-j,--workers", workers, "parallel replicas (overrides campaign.workers; 0: all cores)")
      ->check(CLI::Range(0, 1024));
  granref::analysis::AnalyzeOptions aopt;
  std::string analyze_dir;
  bool no_plots = false;
  auto* analyze = app.add_subcommand("analyze", "fit Eq. 1, the loss scaling and the collapses of a campaign folder; "
                                                "write analysis.json and figures/");
  analyze->add_option("dir", analyze_dir, "results folder of `granref campaign`")->required()->check(CLI::ExistingDirectory);
  analyze->add_option("--tau-min", aopt.tau_min, "fit bins from max(tau_min, factor * delta) on");
  analyze->add_option("--tau-min-factor", aopt.tau_min_factor, "see --tau-min");
  analyze->add_option("--quiet-factor", aopt.quiet_factor,
                      "fit from this factor x the end of the replica's last slip (aftershocks stay out)")
      ->check(CLI::Range(1.0, 100.0));
  analyze->add_flag("--from-last-slip", aopt.from_last_slip,
                    "fit against tau' = tau - (end of the replica's last slip): the last slip as the origin");
  analyze->add_flag("--exclude-slipping", aopt.exclude_slipping, "leave out every replica whose plate slipped again");
  analyze->add_flag("--with-rotation", aopt.with_rotation,
                    "K is the grains' translational plus rotational kinetic energy (K + K_rot; frictional bins only)");
  analyze->add_flag("--no-plots", no_plots, "skip the figures");
  granref::ToySpec toy_spec;
  std::string toy_out;
  auto* toy = app.add_subcommand("toy", "one rattler in a cage (docs/analysis.md): K(t), collisions, fitted exponents");
  toy->add_option("--dimension", toy_spec.dimension, "1 (between two walls) or 3 (FCC cage)")->check(CLI::IsMember({1, 3}));
  toy->add_option("--gap", toy_spec.gap, "free travel, in d")->check(CLI::PositiveNumber);
  toy->add_option("--v0", toy_spec.v0, "initial speed")->check(CLI::PositiveNumber);
  toy->add_option("--e", toy_spec.e, "restitution")->check(CLI::Range(0.01, 1.0));
  toy->add_option("--eps", toy_spec.eps, "imposed epsilon: loss per collision ~ K^(1+eps)")->check(CLI::Range(0.0, 1.0));
  toy->add_option("--t-max", toy_spec.t_max, "duration")->check(CLI::PositiveNumber);
  toy->add_option("--steps-per-contact", toy_spec.steps_per_contact, "dt = t_c / this")->check(CLI::Range(5.0, 1e4));
  toy->add_flag("--soft", toy_spec.soft, "tether the cage grains to their sites (damped springs)");
  toy->add_option("--k-tether", toy_spec.k_tether, "tether stiffness")->check(CLI::PositiveNumber);
  toy->add_option("--eta-tether", toy_spec.eta_tether, "tether damping")->check(CLI::NonNegativeNumber);
  toy->add_option("--seed", toy_spec.seed, "direction of the initial velocity (3D)");
  toy->add_option("-o,--out", toy_out, "output folder (default granref-toy)");
  int toy_seeds = 1;
  toy->add_option("--seeds", toy_seeds, "also run seeds seed..seed+N-1 and report psi's mean and 95% interval")
      ->check(CLI::Range(1, 1000));
  std::string export_dir = "granref-lammps", export_from;
  long long export_steps = 10000;
  auto* exporter = app.add_subcommand("export-lammps", "write an equivalent LAMMPS deck and data file of a case's prepared scene");
  exporter->add_option("case", case_path, "TOML case file (none: the built-in default)")->check(CLI::ExistingFile);
  exporter->add_option("--from", export_from, "export this checkpoint's state instead of preparing the case")
      ->check(CLI::ExistingFile);
  exporter->add_option("-o,--out", export_dir, "output folder");
  exporter->add_option("--steps", export_steps, "steps the deck runs")->check(CLI::Range(0LL, 1000000000LL));
  long long export_dump = 0;
  double export_agitate = 0.0;
  exporter->add_option("--dump-every", export_dump, "the deck dumps every atom's force and torque every so many steps "
                                                    "(dump.forces; 0: none)")->check(CLI::Range(0LL, 1000000000LL));
  exporter->add_option("--agitate", export_agitate, "give the grains random speeds of this rms (and spins of 2x/d) first")
      ->check(CLI::Range(0.0, 10.0));
  std::string forces_from, forces_out = "granref.forces";
  long long forces_steps = 0, forces_every = 0;
  auto* forces = app.add_subcommand("forces", "every particle's force and torque at a checkpoint's state "
                                              "(LAMMPS-dump columns), and after --steps velocity-Verlet steps");
  forces->add_option("checkpoint", forces_from, "e.g. the start.ckpt of export-lammps")->required()->check(CLI::ExistingFile);
  forces->add_option("-o,--out", forces_out, "file to write");
  forces->add_option("--steps", forces_steps, "steps to run after the first frame")->check(CLI::Range(0LL, 1000000000LL));
  forces->add_option("--every", forces_every, "a frame every so many steps (0: the first only)")
      ->check(CLI::Range(0LL, 1000000000LL));
  std::vector<std::string> bench_ckpts;
  std::string bench_engine = "cell_list";
  int bench_rounds = 1;
  long long bench_steps = 10000;
  int bench_threads = 1;
  double bench_skin = 0.0;
  auto* bench = app.add_subcommand("bench", "time steps of checkpoints' states on one engine (JSON lines on stdout)");
  bench->add_option("checkpoints", bench_ckpts, "e.g. the start.ckpt of export-lammps; several: timed interleaved")
      ->required()->check(CLI::ExistingFile);
  bench->add_option("--rounds", bench_rounds, "interleaved chunks per checkpoint (with several)")->check(CLI::Range(1, 100000));
  bench->add_option("--engine", bench_engine, "cell_list or reference")->check(CLI::IsMember({"cell_list", "reference"}));
  bench->add_option("--steps", bench_steps, "steps to time")->check(CLI::Range(1LL, 1000000000LL));
  bench->add_option("--threads", bench_threads, "OpenMP threads of the cell-list force loop")->check(CLI::Range(1, 1024));
  bench->add_option("--skin", bench_skin, "Verlet skin in d (default: the checkpoint's integrate.skin)")
      ->check(CLI::Range(1e-3, 2.0));
  std::string tile_from, tile_out;
  int tile_nx = 1, tile_ny = 1;
  auto* tile = app.add_subcommand("tile", "repeat a checkpoint's state periodically in x and y (a larger scene at rest)");
  tile->add_option("checkpoint", tile_from, "e.g. the start.ckpt of export-lammps")->required()->check(CLI::ExistingFile);
  tile->add_option("-o,--out", tile_out, "checkpoint to write")->required();
  tile->add_option("--nx", tile_nx, "copies along x")->check(CLI::Range(1, 1000));
  tile->add_option("--ny", tile_ny, "copies along y")->check(CLI::Range(1, 1000));
  std::string validate_code = "granref", validate_bin, validate_out = "granref-validate";
  std::vector<std::string> validate_only;
  bool validate_list = false;
  auto* validate = app.add_subcommand("validate", "score a DEM code on scenes with known answers "
                                                  "(docs/validation-of-other-codes.md); exit 1 on any failure");
  validate->add_option("--code", validate_code, "granref, lammps or liggghts")
      ->check(CLI::IsMember({"granref", "lammps", "liggghts"}));
  validate->add_option("--bin", validate_bin, "the code's program (default: lmp or liggghts on PATH)");
  validate->add_option("--only", validate_only, "run only these cases (see --list)");
  validate->add_option("-o,--out", validate_out, "folder for validate.json and the cases' work files");
  validate->add_flag("--list", validate_list, "name the cases and what each checks");
  std::string validate_state;
  validate->add_option("--state", validate_state, "a checkpoint (granref's, or from import-lammps): run the state_* "
                                                  "cases on it too")->check(CLI::ExistingFile);
  std::string import_data, import_out = "imported.ckpt";
  auto* importer = app.add_subcommand("import-lammps", "read a LAMMPS data file (atom_style sphere or granular) as a "
                                                       "granref state: a checkpoint");
  importer->add_option("data", import_data, "types 1 grain, 2 fixed sphere, 3 top-plate member")->required()
      ->check(CLI::ExistingFile);
  importer->add_option("case", case_path, "TOML case for the contact law, pressure and drive (none: the defaults)")
      ->check(CLI::ExistingFile);
  importer->add_option("-o,--out", import_out, "checkpoint to write");
  auto* defaults = app.add_subcommand("defaults", "print every case-file key with its default and accepted range");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*run) return cmd_run(case_path, out_dir);
    if (*resume) return cmd_resume(ckpt, out_dir);
    if (*replica) return cmd_replica(rf);
    if (*campaign) return cmd_campaign(case_path, out_dir, workers);
    if (*analyze) return cmd_analyze(analyze_dir, aopt, !no_plots);
    if (*toy) return cmd_toy(toy_spec, toy_out, toy_seeds);
    if (*exporter) return cmd_export_lammps(case_path, export_from, export_dir, export_steps, export_dump, export_agitate);
    if (*forces) {
      granref::write_forces_of_checkpoint(forces_from, forces_out, forces_steps, forces_every);
      std::cout << "wrote " << forces_out << "\n";
      return 0;
    }
    if (*bench) return cmd_bench(bench_ckpts, bench_engine, bench_steps, bench_threads, bench_skin, bench_rounds);
    if (*tile) return cmd_tile(tile_from, tile_out, tile_nx, tile_ny);
    if (*importer) {
      const auto P = case_or_default(case_path);
      const std::size_t n = granref::import_lammps_checkpoint(import_data, P, import_out);
      std::cout << fmt::format("read {} particles from {}; wrote {}\n", n, import_data, import_out);
      return 0;
    }
    if (*validate) return cmd_validate(validate_code, validate_bin, validate_only, validate_out, validate_list, validate_state);
    if (*defaults) { std::cout << granref::params_to_toml(granref::Params{}); return 0; }
  } catch (const granref::CheckpointError& e) {  // any command that reads a checkpoint: refused, exit 2
    std::cerr << "granref: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
