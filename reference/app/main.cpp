// granref: the command-line program. Wiring only: the flags of every command,
// then the command (commands.hpp) under the one exit-code policy
// (exit_policy.hpp): 0 done, 1 a check failed or an I/O error, 2 bad input, 3
// unstable. The command-line parser's own errors are bad input too.
#include <csignal>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_policy.hpp"
#include "granref/protocol/stop.hpp"
#include "mpi_campaign.hpp"

using namespace granref::app;

namespace {
extern "C" void on_stop_signal(int) { granref::request_stop(); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granref: reference DEM engine and verification suite for rattler aging in sheared granular packings"};
  app.set_version_flag("--version", std::string("granref ") + GRANREF_VERSION + " (MPI campaigns: " +
                                        (built_with_mpi() ? "on" : "off") + ")");
  app.require_subcommand(1);
  std::string case_path, out_dir;
  auto* run = app.add_subcommand("run", "prepare the stick-slip scene and drive it; an absent CASE is the built-in default");
  run->add_option("case", case_path, "TOML case file (empty file or none: the paper's scene)")->check(CLI::ExistingFile);
  run->add_option("-o,--out", out_dir, "output folder (overrides output.dir)");
  std::string ckpt;
  auto* resume = app.add_subcommand("resume", "continue a driven run from one of its checkpoints (<prefix>.latest.ckpt)");
  resume->add_option("checkpoint", ckpt, "checkpoint file")->required()->check(CLI::ExistingFile);
  resume->add_option("-o,--out", out_dir, "output folder holding the run's .partial files (default: the stored one)");
  std::string replica_ckpt, replica_case;
  granref::Overrides ro;
  double r_delta = NAN, r_Q = NAN, r_tau_max = NAN;
  int r_bins = 0;
  std::string r_out, r_prefix;
  auto* replica = app.add_subcommand("replica", "evolve a copy of a slip's end state with the spring end frozen (V_d = 0)");
  replica->add_option("checkpoint", replica_ckpt, "<prefix>.slip-NNNN.ckpt of a driven run, a replica's start.ckpt, or its latest.ckpt (resumes it with its own settings)")
      ->required()->check(CLI::ExistingFile);
  replica->add_option("case", replica_case, "TOML case file for the [replica] and [rattler] settings")->check(CLI::ExistingFile);
  replica->add_option("--delta", r_delta, "t_c = t_s + delta (overrides replica.delta)");
  replica->add_option("--Q", r_Q, "rattler velocity factor at t_c (overrides replica.Q)");
  replica->add_option("--tau-max", r_tau_max, "end, in tau = t - t_s (overrides replica.tau_max)");
  replica->add_option("--bins-per-decade", r_bins, "log bins of tau per decade");
  replica->add_flag("--snapshots", ro.snapshots, "VTU/PVD and LAMMPS dump at t_c and every decade of tau");
  replica->add_option("-o,--out", r_out, "output folder (overrides output.dir)");
  replica->add_option("--prefix", r_prefix, "file stem (default: replica)");
  int workers = 0;
  auto* campaign = app.add_subcommand("campaign", "driven run, then every replica of the case's [[campaign.set]], "
                                                  "in parallel; resumable (re-run the same command)");
  campaign->add_option("case", case_path, "TOML case file (none: the built-in default)")->check(CLI::ExistingFile);
  campaign->add_option("-o,--out", out_dir, "results folder (overrides output.dir)");
  campaign->add_option("-j,--workers", workers, "parallel replicas (overrides campaign.workers; 0: all cores)")
      ->check(CLI::Range(0, 1024));
  granref::CampaignMode cmode;
  auto* plan_flag = campaign->add_flag("--plan", cmode.plan,
                                       "do the driven run, then write plan.json and tasks.txt (one command per replica) "
                                       "instead of running the replicas");
  campaign->add_option("--task", cmode.task, "run task K of the folder's plan.json only (a job array's element)")
      ->check(CLI::Range(0, 100000000))
      ->excludes(plan_flag);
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
  validate->add_option("--code", validate_code, "granref, lammps, liggghts, yade (through validation/adapters/yade.py), "
                                               "or cmd: any code through an adapter (--run)")
      ->check(CLI::IsMember({"granref", "lammps", "liggghts", "yade", "cmd"}));
  std::string validate_run, validate_convention = "restitution";
  validate->add_option("--run", validate_run, "--code cmd: the adapter's command, run in each case's folder with "
                                              "{case_dir} replaced by it (docs/validation-of-other-codes.md)");
  auto* convention_flag = validate->add_option("--damping-convention", validate_convention,
                       "--code cmd or yade: restitution (eta per pair from e, granref's) or mass_velocity (one "
                       "gamma_n, eta = m_eff gamma_n, as LAMMPS' gran styles)")
      ->check(CLI::IsMember({"restitution", "mass_velocity"}));
  validate->add_option("--bin", validate_bin, "the code's program (default: lmp, liggghts or yade on PATH)");
  validate->add_option("--only", validate_only, "run only these cases (see --list)");
  validate->add_option("-o,--out", validate_out, "folder for validate.json and the cases' work files");
  validate->add_flag("--list", validate_list, "name the cases and what each checks");
  std::string validate_state;
  validate->add_option("--state", validate_state, "a checkpoint (granref's, or from import-lammps): run the state_* "
                                                  "cases on it too")->check(CLI::ExistingFile);
  std::string validate_junit;
  validate->add_option("--junit", validate_junit, "also write the checks as JUnit XML to this file (CI dashboards)");
  ImportFlags imp;
  auto* importer = app.add_subcommand("import-lammps", "read a LAMMPS data file (atom_style sphere or granular) as a "
                                                       "granref state: a checkpoint; says what it assumed");
  importer->add_option("data", imp.data, "the data file (every type a mobile grain unless mapped)")->required()
      ->check(CLI::ExistingFile);
  importer->add_option("case", imp.case_path, "TOML case for the contact law, pressure and drive")->check(CLI::ExistingFile);
  importer->add_flag("--defaults", imp.defaults, "use granref's default law instead of a case file");
  importer->add_option("--fixed-types", imp.roles.fixed_types, "atom types that are fixed spheres");
  importer->add_option("--plate-types", imp.roles.plate_types, "atom types that make the rigid top plate");
  importer->add_flag("--periodic-z", imp.roles.periodic_z, "the deck's boundary is periodic in z (boundary p p p)");
  importer->add_option("-o,--out", imp.out, "checkpoint to write");
  importer->add_option("--deck", imp.deck, "the LAMMPS input that wrote the data file: its pair style, timestep, fix "
                                           "wall/gran and fix gravity give the law (the case file, if any, the rest)")
      ->check(CLI::ExistingFile);
  std::string rd_deck, rd_data, rd_out = "replay";
  long long rd_steps = 40, rd_every = 20;
  auto* replay = app.add_subcommand("replay-deck", "a user's LAMMPS deck made a replay of a data file: its own law and "
                                                   "fixes, read_data, a dump (docs/validation-of-other-codes.md)");
  replay->add_option("deck", rd_deck, "the user's LAMMPS input")->required()->check(CLI::ExistingFile);
  replay->add_option("data", rd_data, "the data file to replay")->required()->check(CLI::ExistingFile);
  replay->add_option("-o,--out", rd_out, "folder for in.replay and scene.data");
  replay->add_option("--steps", rd_steps, "steps to run")->check(CLI::Range(0LL, 1000000000LL));
  replay->add_option("--dump-every", rd_every, "a dump frame every so many steps")->check(CLI::Range(1LL, 1000000000LL));
  auto* defaults = app.add_subcommand("defaults", "print every case-file key with its default and accepted range");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints the message (or the help)
    return rc == 0 ? kDone : kBadInput;
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  granref::Overrides o;
  if (!out_dir.empty()) o.out_dir = out_dir;
  if (workers > 0) o.workers = workers;
  if (!std::isnan(r_delta)) ro.delta = r_delta;
  if (!std::isnan(r_Q)) ro.Q = r_Q;
  if (!std::isnan(r_tau_max)) ro.tau_max = r_tau_max;
  if (r_bins > 0) ro.bins_per_decade = r_bins;
  if (!r_out.empty()) ro.out_dir = r_out;
  if (!r_prefix.empty()) ro.prefix = r_prefix;
  return guarded([&] {
    if (*run) return cmd_run(case_path, o);
    if (*resume) return cmd_resume(ckpt, out_dir);
    if (*replica) return cmd_replica(replica_ckpt, replica_case, ro);
    if (*campaign) {
      cmode.program = granref::app::program_path(argv[0]);
      return cmd_campaign(case_path, o, cmode);
    }
    if (*analyze) return cmd_analyze(analyze_dir, aopt, !no_plots);
    if (*toy) return cmd_toy(toy_spec, toy_out, toy_seeds);
    if (*exporter) return cmd_export_lammps(case_path, export_from, export_dir, export_steps, export_dump, export_agitate);
    if (*forces) return cmd_forces(forces_from, forces_out, forces_steps, forces_every);
    if (*bench) return cmd_bench(bench_ckpts, bench_engine, bench_steps, bench_threads, bench_skin, bench_rounds);
    if (*tile) return cmd_tile(tile_from, tile_out, tile_nx, tile_ny);
    if (*importer) return cmd_import_lammps(imp);
    if (*replay) return cmd_replay_deck(rd_deck, rd_data, rd_out, rd_steps, rd_every);
    if (*validate) {
      if ((validate_code == "cmd") != !validate_run.empty())
        throw granref::InputError(validate_code == "cmd" ? "validate --code cmd: --run 'PROGRAM {case_dir}' names the adapter"
                                                : "validate --run: only with --code cmd");
      if (validate_code == "cmd" && !validate_bin.empty()) throw granref::InputError("validate --bin: not with --code cmd (--run names the program)");
      if (validate_code == "yade") validate_run = granref::app::yade_adapter(validate_bin);
      const bool adapter = validate_code == "cmd" || validate_code == "yade";
      if (!adapter && convention_flag->count() > 0)
        throw granref::InputError("validate --damping-convention: only with --code cmd or yade (the other codes' "
                                  "conventions are their own)");
      return cmd_validate(validate_code, adapter ? validate_run : validate_bin, validate_only, validate_out,
                          validate_list, validate_state, validate_junit,
                          validate_convention == "mass_velocity" ? granref::contact::Damping::mass_velocity
                                                                 : granref::contact::Damping::restitution);
    }
    if (*defaults) return cmd_defaults();
    return int(kBadInput);
  });
}
