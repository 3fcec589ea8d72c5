// granref: the command-line program. Thin: parse, call protocol/, report.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/protocol/drive.hpp"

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
  try {
    return report_drive(granref::resume_driven(ckpt, progress_printer(), out_dir));
  } catch (const granref::CheckpointError& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return 2;
  }
}

int cmd_run(const std::string& case_path, const std::string& out_dir) {
  granref::Params P;
  try {
    P = case_path.empty() ? granref::Params{} : granref::load_case(case_path);
    if (!out_dir.empty()) P.output.dir = out_dir;
    granref::validate(P, case_path.empty() ? "built-in default case" : case_path);
  } catch (const granref::CaseError& e) {
    std::cerr << "granref: bad case file: " << e.what() << "\n";
    return 2;
  }
  return report_drive(granref::run_driven(P, progress_printer()));
}

}  // namespace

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
  auto* defaults = app.add_subcommand("defaults", "print every case-file key with its default and accepted range");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*run) return cmd_run(case_path, out_dir);
    if (*resume) return cmd_resume(ckpt, out_dir);
    if (*defaults) { std::cout << granref::params_to_toml(granref::Params{}); return 0; }
  } catch (const std::exception& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
