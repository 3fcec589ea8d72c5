#include "granref/protocol/state.hpp"
#include "granref/protocol/drive.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "granref/integrate/integrator.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/observe/metadata.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/protocol/resumable_run.hpp"
#include "granref/protocol/stop.hpp"

namespace granref {
namespace {

const std::vector<std::string> kSeriesColumns = {
    "t", "X", "VX", "Z", "VZ", "X_end", "F_spring", "K_grains", "K_plate", "U_elastic", "U_spring",
    "U_pressure", "D", "W_drive", "E_total", "residual", "n_contacts", "max_overlap",
    "K_rot", "U_t", "D_n", "D_t", "D_slide", "n_sliding"};
const std::vector<std::string> kSlipColumns = {"index", "t_start", "t_s", "duration", "S",
                                               "stress_drop", "F_before", "F_after"};

std::string stem_of(const Params& P) {
  return (std::filesystem::path(P.output.dir) / P.output.prefix).string();
}

// The run's tables, in the order of ResumableRun's table(i).
enum Table : std::size_t { kSeries, kSlips };
std::vector<TableSpec> tables_of(const Params& P) {
  return {{"series",
           {"granref " GRANREF_VERSION " run: driven stick-slip; parameters in " + P.output.prefix + ".json",
            "energies in k_m d^2; E_total = K_grains + K_rot + K_plate + U_elastic + U_t + "
            "U_spring + U_pressure + D - W_drive; residual = E_total - E0; D = D_n + D_t + "
            "D_slide to first order in dt"},
           kSeriesColumns},
          {"slips", {"granref " GRANREF_VERSION " slip catalogue; S = plate displacement"}, kSlipColumns}};
}

ResumableRun fresh_run(const Params& P) {
  return ResumableRun(CheckpointKind::driven, stem_of(P), tables_of(P), P.run.dump_every > 0);
}

ResumableRun resumed_run(const Params& P, const nlohmann::json& outputs) {
  return ResumableRun(CheckpointKind::driven, stem_of(P), tables_of(P), P.run.dump_every > 0, outputs);
}

nlohmann::json prepare_json(const PrepareReport& r) {
  return {{"t", r.t}, {"steps", r.steps}, {"K_per_grain", r.K_per_grain}, {"Z_top", r.Z_top}, {"gap", r.gap}};
}
PrepareReport prepare_from_json(const nlohmann::json& j) {
  PrepareReport r;
  r.t = j.at("t"); r.steps = j.at("steps"); r.K_per_grain = j.at("K_per_grain"); r.Z_top = j.at("Z_top");
  r.gap = j.at("gap");
  return r;
}

// The loop shared by a fresh and a resumed run. Checkpoints are written at the
// end of an iteration, after every output of that step, so a resumed loop
// carries on with the next step exactly as the uninterrupted one does.
DriveReport drive_loop(const Params& P, System& s, Engine& engine, SlipDetector& detector, ResumableRun& run,
                       const PrepareReport& prep, const Progress& progress, const std::string& resumed_from) {
  DriveReport rep;
  rep.prepare = prep;
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  auto integ = make_integrator(parse_method(P.integrate.method), cfg, P.integrate.tolerance);
  integ->assume_forces_current();  // prepared or restored: p.f is the state's
  auto spring_force = [&] { return s.k_m * (s.X_end - s.top.X); };
  auto sample = [&] {
    integ->synchronize(s, engine);  // the ledger reads s.last
    const Ledger l = ledger(s);
    run.table(kSeries).row({s.t, s.top.X, s.top.VX, s.top.Z, s.top.VZ, s.X_end, spring_force(), l.K_grains, l.K_plate,
                   l.U_elastic, l.U_spring, l.U_pressure, l.D, l.W_drive, l.E_total, l.residual,
                   double(s.last.n_contacts), s.last.max_overlap, l.K_rot, l.U_t, l.D_n, l.D_t, l.D_slide,
                   double(s.last.n_sliding)});
  };
  Cadence cadence(cfg.dt);
  const long long n_steps = std::llround(P.run.t_max / cfg.dt);
  const long long sample_steps = cadence.steps_of(P.run.sample_every);
  auto checkpoint = [&](const std::string& path, const nlohmann::json& extra) {
    nlohmann::json fields = {{"detector", state_to_json(detector.state())}, {"prepare", prepare_json(prep)}};
    fields.update(extra);
    run.checkpoint(path, s, P, *integ, engine, std::move(fields));
  };
  const auto stop_reached = [&] {
    return P.run.stop_after_slips > 0 && int(detector.slips().size()) >= P.run.stop_after_slips;
  };
  for (int k = 0; k < int(detector.slips().size()); ++k) rep.slip_checkpoints.push_back(slip_checkpoint_path(P, k));

  if (resumed_from.empty()) {  // a fresh run: the initial state opens the outputs
    sample();
    if (run.dump()) { run.dump()->frame(s); run.vtu()->frame(s, s.t); }
  }
  std::optional<Slip> slip;  // of the step just done
  cadence
      .each_step([&](long long) {
        slip = detector.update(s.t, s.top.X, s.top.VX, spring_force());
        if (slip)
          run.table(kSlips).row({double(slip->index), slip->t_start, slip->t_s, slip->duration, slip->S, slip->stress_drop,
                        slip->F_before, slip->F_after});
      })
      .every(sample_steps, [&](long long) { sample(); })
      .every(run.dump() ? cadence.steps_or_never(P.run.dump_every) : 0, [&](long long) {
        run.dump()->frame(s);
        run.vtu()->frame(s, s.t);
      })
      .each_step([&](long long) {
        if (!slip) return;
        rep.slip_checkpoints.push_back(slip_checkpoint_path(P, slip->index));
        checkpoint(rep.slip_checkpoints.back(), {{"slip", *slip}});
      })
      .every(cadence.steps_or_never(P.run.checkpoint_every),
             [&](long long) { checkpoint(stem_of(P) + ".latest.ckpt", nlohmann::json::object()); })
      .every(cadence.steps_of(1.0), [&](long long) { if (progress) progress("drive", s.t, P.run.t_max); });
  const auto wall0 = std::chrono::steady_clock::now();
  const long long step0 = s.step;
  long long k = s.step;  // the cadence counts the state's own steps
  rep.error = ResumableRun::run_loop(cadence, k, n_steps, [&] { integ->step(s, engine); },
                                     [&] { return stop_reached() || stop_requested(); });
  rep.stop_reason = !rep.error.empty() ? "instability" : stop_reached() ? "stop_after_slips"
                    : stop_requested()  ? "signal" : "t_max";
  if (rep.stop_reason == "signal") checkpoint(stem_of(P) + ".latest.ckpt", nlohmann::json::object());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (s.step % sample_steps != 0 || !rep.error.empty()) sample();  // the last state is always in the series

  rep.slips = detector.slips();
  rep.ongoing = detector.ongoing(s.t, s.top.X, spring_force());
  rep.t_end = s.t;
  rep.steps = s.step;
  rep.wall_seconds = wall;
  const long long done = s.step - step0;
  rep.seconds_per_particle_step = done > 0 ? wall / (double(done) * double(s.p.size())) : 0.0;

  const std::string stem = stem_of(P);
  nlohmann::json j;
  j["granref_version"] = GRANREF_VERSION;
  j["command"] = "run";
  j["parameters"] = params_to_json(P);
  j["derived"] = derived_json(s, P);
  j["prepare"] = prepare_json(rep.prepare);
  j["outcome"] = {{"t_end", rep.t_end}, {"steps", rep.steps}, {"wall_seconds", rep.wall_seconds},
                  {"seconds_per_particle_step", rep.seconds_per_particle_step},
                  {"status", !rep.error.empty() ? "unstable" : rep.stop_reason == "signal" ? "interrupted" : "completed"},
                  {"stop_reason", rep.stop_reason}, {"error", rep.error},
                  {"final_residual", ledger(s).residual}, {"resumed_from", resumed_from}};
  j["slips"] = rep.slips;
  j["slip_checkpoints"] = rep.slip_checkpoints;
  if (rep.ongoing) j["ongoing_slip"] = *rep.ongoing;

  if (rep.stop_reason == "signal") {  // resumable: the outputs stay .partial, the checkpoint above points into them
    write_json_atomic(stem + ".json", j);
    rep.files = {stem + ".latest.ckpt", stem + ".json"};
    rep.final_state = s;
    return rep;
  }
  rep.files = run.commit();
  write_json_atomic(stem + ".json", j);
  rep.files.insert(rep.files.begin() + kSlips + 1, stem + ".json");  // after the tables
  rep.final_state = s;
  return rep;
}

}  // namespace

std::string slip_checkpoint_path(const Params& P, int slip_index) {
  return fmt::format("{}.slip-{:04d}.ckpt", stem_of(P), slip_index);
}

DriveReport run_driven(const Params& P, const Progress& progress) {
  std::filesystem::create_directories(P.output.dir);
  System s = build_stick_slip(P);
  auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
  const PrepareReport prep =
      prepare_packing(s, *engine, P, [&](double t) { if (progress) progress("prepare", t, P.prepare.t_max); });
  start_drive(s, *engine, P);
  ResumableRun run = fresh_run(P);
  SlipDetector detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly);
  return drive_loop(P, s, *engine, detector, run, prep, progress, "");
}

DriveReport resume_driven(const std::string& path, const Progress& progress, const std::string& output_dir) {
  Checkpoint c = load_checkpoint(path);
  if (kind_of(c.protocol) != CheckpointKind::driven)
    throw CheckpointError(path + ": not a driven-run checkpoint (kind " + kind_text(c.protocol) + ")");
  if (!output_dir.empty()) c.params.output.dir = output_dir;
  const Params& P = c.params;
  auto engine = make_engine(P.integrate.engine, engine_config_for(c.system, P.integrate));
  SlipDetector detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly);
  detector.restore(state_from_json(c.protocol.at("detector")));
  ResumableRun run = resumed_run(P, c.protocol.at("outputs"));
  return drive_loop(P, c.system, *engine, detector, run, prepare_from_json(c.protocol.at("prepare")), progress, path);
}

}  // namespace granref
