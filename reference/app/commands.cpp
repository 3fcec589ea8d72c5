#include "commands.hpp"

#include <cstdint>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "exit_policy.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/io/resources.hpp"
#include "granref/protocol/campaign.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/protocol/replica.hpp"
#include "granref/protocol/state.hpp"
#include "granref/io/lammps_deck.hpp"
#include "granref/validate/forces.hpp"
#include "granref/validate/tools.hpp"
#include "granref/validate/validate.hpp"
#include "mpi_campaign.hpp"
#include "progress.hpp"

namespace granref::app {
namespace {

std::string case_name(const std::string& path) { return path.empty() ? "built-in default case" : path; }

// The run's end in one line: why it stopped.
std::string stop_line(const DriveReport& rep, const Params& P) {
  if (rep.stop_reason == "stop_after_slips")
    return fmt::format("stopped after {} slip{} (run.stop_after_slips = {}) at t = {:.2f}", rep.slips.size(),
                       rep.slips.size() == 1 ? "" : "s", P.run.stop_after_slips, rep.t_end);
  if (rep.stop_reason == "t_max") return fmt::format("stopped at t = {:.2f} (run.t_max = {})", rep.t_end, P.run.t_max);
  if (rep.stop_reason == "signal")
    return fmt::format("interrupted by a signal at t = {:.2f}; resume with: granref resume {}", rep.t_end,
                       rep.files.empty() ? std::string("<dir>/run.latest.ckpt") : rep.files.front());
  return fmt::format("stopped unstable at t = {:.2f}: {}", rep.t_end, rep.error);
}

int report_drive(const DriveReport& rep, const Params& P, const ProgressPrinter& progress) {
  progress.end_line();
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
  std::cout << stop_line(rep, P) << "\n";
  if (!rep.error.empty()) {
    std::cerr << "granref: " << rep.error << "\n";
    return kUnstable;
  }
  return rep.stop_reason == "signal" ? kInterrupted : kDone;
}

}  // namespace

int cmd_run(const std::string& case_path, const Overrides& o) {
  Params P = load_case_or_defaults(case_path);
  apply_overrides(P, o);
  validate(P, case_name(case_path));
  ProgressPrinter progress;
  return report_drive(run_driven(P, std::ref(progress)), P, progress);
}

int cmd_resume(const std::string& ckpt, const std::string& out_dir) {
  ProgressPrinter progress;
  const DriveReport rep = resume_driven(ckpt, std::ref(progress), out_dir);
  Params P = read_checkpoint(ckpt).params;
  return report_drive(rep, P, progress);
}

int cmd_replica(const std::string& checkpoint, const std::string& case_path, const Overrides& o) {
  Params P = load_case_or_defaults(case_path);
  Overrides with_prefix = o;
  if (!with_prefix.prefix) with_prefix.prefix = "replica";
  apply_overrides(P, with_prefix);
  ProgressPrinter progress;
  progress.counting("tau");
  const auto rep = run_replica(checkpoint, P, [&](double tau, double tau_max) { progress("replica", tau, tau_max); });
  progress.end_line();
  if (rep.interrupted) {
    std::cout << fmt::format("interrupted by a signal at tau = {:.4g}; resume with: granref replica {} -o {} --prefix {}\n",
                             rep.tau_end, rep.files.front(), P.output.dir, P.output.prefix);
    return kInterrupted;
  }
  std::cout << fmt::format("replica of slip {} (t_s = {:.3f}): t_c = t_s + {}, Q = {}; {} rattlers at t_c ({:.1f}%); "
                           "tau_end = {:.4g}, K = {:.4g} -> {:.4g}; {:.3g} s wall ({:.3g} s per decade of tau)\n",
                           rep.slip.index, rep.t_s, rep.delta, rep.Q, rep.at_start.n_rattlers,
                           100 * rep.at_start.fraction, rep.tau_end, rep.K_after_rescale, rep.K_end, rep.wall_seconds,
                           rep.wall_seconds_per_decade);
  for (const auto& file : rep.files) std::cout << "wrote " << file << "\n";
  if (!rep.error.empty()) {
    std::cerr << "granref: " << rep.error << "\n";
    return kUnstable;
  }
  return kDone;
}

std::string program_path(const char* argv0) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : self.string();
}

int cmd_campaign(const std::string& case_path, const Overrides& o, const CampaignMode& mode) {
  Params P = load_case_or_defaults(case_path);
  apply_overrides(P, o);
  validate(P, case_name(case_path));
  validate_replica(P, case_name(case_path));
  // Under mpirun or srun: one campaign over the ranks (without --plan or
  // --task, which are one process's part of a job array whatever launched it).
  const int ranks = launcher_world_size();
  if (!mode.plan && mode.task < 0 && (ranks > 1 || (ranks < 0 && built_with_mpi()))) return campaign_over_ranks(P);
  const auto rep = run_campaign(P, &std::cout, mode);
  if (mode.plan) {
    std::cout << fmt::format("campaign plan: {} slips, {} tasks ({} not done); run them in any order, e.g. "
                             "`xargs -P 4 -I CMD sh -c CMD < {}/tasks.txt`, then this command without --plan gathers\n",
                             rep.slips_found, rep.replicas_total, rep.replicas_pending, P.output.dir);
    return kDone;
  }
  if (mode.task >= 0) return rep.replicas_failed ? kUnstable : kDone;
  if (!rep.redone.empty() || rep.replicas_elsewhere)
    std::cout << fmt::format("campaign: {} replicas run again (their files did not verify), {} left to other processes\n",
                             rep.redone.size(), rep.replicas_elsewhere);
  std::cout << fmt::format("campaign: {} slips, {} replicas ({} run now, {} already done, {} failed) in {:.1f} s; "
                           "manifest {}\n", rep.slips_found, rep.replicas_total, rep.replicas_run,
                           rep.replicas_skipped, rep.replicas_failed, rep.wall_seconds, rep.manifest);
  return rep.replicas_failed ? kUnstable : kDone;
}

int cmd_analyze(const std::string& dir, const analysis::AnalyzeOptions& opt, bool plots) {
  std::string table;
  nlohmann::json summary;
  try {
    summary = analysis::analyze_campaign(dir, opt, &table);
  } catch (const std::exception& e) {  // a folder that is no (whole) campaign, or bins that do not parse
    throw InputError("cannot analyze " + dir + ": " + e.what());
  }
  std::cout << table;
  const std::string path = (std::filesystem::path(dir) / "analysis.json").string();
  write_json_atomic(path, summary);
  std::cout << "wrote " << path << std::endl;
  if (!plots) return kDone;
  std::cout << "figures by " << plot_script("plot_campaign.py", GRANREF_SOURCE_DIR) << std::endl;
  const int rc = run_plot_script("plot_campaign.py", {dir}, GRANREF_SOURCE_DIR);
  if (rc != 0) {
    std::cerr << "granref: the figures failed (plot_campaign.py exited " << rc << "); analysis.json is written\n";
    return kFailed;
  }
  std::cout << "figures in " << (std::filesystem::path(dir) / "figures").string() << std::endl;
  return kDone;
}

int cmd_toy(const ToySpec& spec, const std::string& out_dir, int seeds) {
  const auto r = run_toy(spec);
  const auto f = fit_toy(r, toy_fit_start(r));  // fit bias below 2% (toy.hpp)
  const std::string dir = out_dir.empty() ? "granref-toy" : out_dir;
  write_toy_outputs(r, f, dir);
  std::cout << fmt::format("toy ({}D{}, gap {}, e {}, eps {}): {} collisions; psi = {:.3f} (2/(1+2 eps) = {:.3f}; "
                           "fit s.e. {:.3f} on this one trajectory, not its uncertainty: the spread between "
                           "trajectories is larger, see --seeds); collision rate ~ K^{:.3f}; loss per collision "
                           "~ K^{:.3f}\n",
                           spec.dimension, spec.soft ? " soft cage" : "", spec.gap, spec.e, spec.eps,
                           r.collisions.size(), f.psi, toy_psi_prediction(spec.eps), f.se_psi, f.rate_vs_K.c1,
                           f.loss_vs_K.c1);
  if (seeds >= 2) {
    const auto e = toy_ensemble(spec, seeds);
    std::string each;
    for (double p : e.psi) each += fmt::format("{}{:.3f}", each.empty() ? "" : ", ", p);
    std::cout << fmt::format("psi over {} seeds ({}..{}): {:.3f} +- {:.3f} (95% Student-t interval of the mean; "
                             "per seed {})\n",
                             seeds, spec.seed, spec.seed + std::uint64_t(seeds) - 1, e.mean, e.half_width_95, each);
  }
  std::cout << "wrote " << dir << "/toy.bins.tsv, toy.collisions.tsv, toy.json\n";
  return kDone;
}

int cmd_export_lammps(const std::string& case_path, const std::string& from, const std::string& dir, long long steps,
                      long long dump_every, double agitate) {
  const Params P = load_case_or_defaults(case_path);
  if (from.empty()) std::cerr << "preparing the packing (as granref run does)...\n";
  const auto e = export_lammps_state(P, from, dir, steps, dump_every, agitate);
  if (e.histories_dropped)
    std::cerr << "export-lammps: " << e.histories_dropped << " contact histories dropped (LAMMPS cannot read them); "
              << "start.ckpt is the state LAMMPS gets\n";
  std::cout << fmt::format("wrote {}, {} (gamma_n = {}) and {}; run: cd {} && lmp -in in.granref\n", e.deck.deck,
                           e.deck.data, e.deck.gamma_n, e.start_checkpoint, dir);
  std::cout << fmt::format("types in the data file: 1 grain, 2 fixed sphere, 3 top plate; to read it back: "
                           "granref import-lammps {} CASE --fixed-types 2 --plate-types 3\n", e.deck.data);
  return kDone;
}

int cmd_forces(const std::string& checkpoint, const std::string& out, long long steps, long long every) {
  write_forces_of_checkpoint(checkpoint, out, steps, every);
  std::cout << "wrote " << out << "\n";
  return kDone;
}

int cmd_bench(const std::vector<std::string>& ckpts, const std::string& engine_kind, long long steps, int threads,
              double skin, int rounds) {
  for (const auto& r : bench_checkpoints(ckpts, engine_kind, steps, threads, skin, rounds)) std::cout << r.dump() << "\n";
  return kDone;
}

int cmd_tile(const std::string& from, const std::string& out, int nx, int ny) {
  const TiledState t = tile_checkpoint(from, nx, ny);
  write_checkpoint(out, t.system, t.params, protocol_record(CheckpointKind::tiled, {{"from", from}, {"nx", nx}, {"ny", ny}}));
  std::cout << fmt::format("wrote {}: {} grains, {} particles, box {} x {}\n", out, t.params.scene.N, t.system.p.size(),
                           t.params.scene.Lx, t.params.scene.Ly);
  return kDone;
}

int cmd_import_lammps(const ImportFlags& f) {
  if (f.case_path.empty() && !f.defaults && f.deck.empty())
    throw std::invalid_argument(
        "import-lammps: a data file holds no contact law. Give the deck that wrote it (--deck IN: its pair style, "
        "walls and gravity), or a case file with it (the keys to set, in [contact]: normal, k_n, damping with e or "
        "gamma_n, mu, kt_over_kn, gamma_t; in [scene]: pressure and top_plate_mass for a top plate; in [drive]: k_m, "
        "V_d; `granref defaults` lists them), or --defaults for granref's own");
  if (!f.case_path.empty() && f.defaults) throw std::invalid_argument("import-lammps: a case file or --defaults, not both");
  Params P = load_case_or_defaults(f.case_path);
  std::string source = f.defaults ? std::string("granref's defaults (--defaults)") : f.case_path;
  ImportRoles roles = f.roles;
  std::vector<std::string> deck_lines;
  if (!f.deck.empty()) {  // the law from the user's deck; the case (or the defaults) for the rest
    const LammpsDeck deck = read_lammps_deck(f.deck, P);
    P = deck.params;
    roles.periodic_z = roles.periodic_z || deck.periodic_z;
    source = "the deck " + f.deck;
    deck_lines = deck.read;
  }
  const ImportedState st = import_lammps_checkpoint(f.data, P, roles, source, f.out);
  for (const auto& line : deck_lines) std::cout << "read " << line << "\n";
  for (const auto& line : st.summary) std::cout << line << "\n";
  std::cout << "wrote " << f.out << "\nto compare force for force with LAMMPS replaying this data file:\n";
  if (!f.deck.empty()) {
    for (const auto& c : replay_commands_of_deck(f.out, f.deck, f.data)) std::cout << "  " << c << "\n";
  } else {
    for (const auto& c : replay_commands(f.out)) std::cout << "  " << c << "\n";
  }
  return kDone;
}

int cmd_replay_deck(const std::string& deck, const std::string& data, const std::string& out, long long steps,
                    long long dump_every) {
  const LammpsDeck d = read_lammps_deck(deck, Params{});
  write_replay_deck(d, data, out, steps, dump_every);
  std::cout << "wrote " << out << "/in.replay (" << deck << "'s law and fixes, read_data scene.data, a dump every "
            << dump_every << " steps, " << steps << " steps) and " << out << "/scene.data; run: cd " << out
            << " && lmp -in in.replay\n";
  return kDone;
}

std::string yade_adapter(const std::string& yade_bin) {
  try {
    const std::string run = validation::yade_command(adapter_script("yade.py", GRANREF_SOURCE_DIR), yade_bin);
    std::cerr << "validate yade: each case through " << run << "\n";
    return run;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("validate --code yade: {}", e.what()));
  }
}

int cmd_validate(const std::string& code, const std::string& bin, const std::vector<std::string>& only,
                 const std::string& out, bool list, const std::string& state, const std::string& junit,
                 contact::Damping convention) {
  if (list) {
    for (const auto& c : validation::cases()) std::cout << fmt::format("{:<26} {}\n", c.name, c.what);
    for (const auto& c : validation::state_cases()) std::cout << fmt::format("{:<26} {}\n", c.name, c.what);
    return kDone;
  }
  if (!junit.empty()) {  // written at the end; its folder must be writable before any case runs
    try {
      const auto parent = std::filesystem::path(junit).parent_path();
      if (!parent.empty()) std::filesystem::create_directories(parent);
      write_file_atomic(junit, "");
    } catch (const std::exception& e) {
      throw IoError(fmt::format("validate --junit {}: cannot be written ({}); no case was run", junit, e.what()));
    }
  }
  const auto rep = validation::run_validation(
      code, bin, only, out, [](const std::string& line) { std::cerr << line << "\n"; }, state, convention);
  std::cout << validation::table(rep.results) << "wrote " << rep.json_path << "\n";
  if (!junit.empty()) {
    write_file_atomic(junit, validation::to_junit(rep.results, code));
    std::cout << "wrote " << junit << "\n";
  }
  if (rep.checks == 0) {
    std::cerr << "granref: validate checked nothing (every case named was not run on " << code
              << "): that is no pass (exit " << int(kNothingChecked) << ")\n";
    return kNothingChecked;
  }
  return rep.pass ? kDone : kFailed;
}

int cmd_defaults() {
  std::cout << params_to_toml(Params{});
  // The tables a case has none of by default, commented (for imported states, not the stick-slip scene).
  std::cout << "\n# [[wall]]    # a flat wall normal to z: none by default\n"
               "# z = 0.0    # any finite number\n"
               "# side = \"floor\"    # one of \"floor\" \"ceiling\"\n"
               "# material = 1    # [1, 4]\n"
               "\n# [[material]]    # hertz_material's materials (1 to 4): none by default\n"
               "# E = (required)    # (0, inf)\n"
               "# nu = (required)    # (-1, 0.5)\n";
  return kDone;
}

}  // namespace granref::app
