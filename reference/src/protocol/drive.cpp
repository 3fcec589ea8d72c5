#include "granref/protocol/drive.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "granref/contact/spring_dashpot.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/output.hpp"
#include "granref/observe/ledger.hpp"

namespace granref {
namespace {

nlohmann::json slip_json(const Slip& s) {
  return {{"index", s.index}, {"t_start", s.t_start}, {"t_s", s.t_s}, {"duration", s.duration},
          {"S", s.S}, {"F_before", s.F_before}, {"F_after", s.F_after}, {"stress_drop", s.stress_drop}};
}

nlohmann::json derived_json(const System& s, const Params& P) {
  nlohmann::json j;
  const auto& t = s.contact;
  const char* names[3] = {"grain", "bottom_plate", "top_plate"};
  j["zeta"] = contact::damping_ratio(P.contact.e);
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      if (!t.interacts[a][b]) continue;
      const std::string key = std::string(names[a]) + "-" + names[b];
      j["contacts"][key] = {{"m_eff", t.m_eff[a][b]},
                            {"eta", t.eta[a][b]},
                            {"t_c", contact::contact_time(t.k_n, t.eta[a][b], t.m_eff[a][b])},
                            {"e_clamped", contact::restitution_clamped(t.k_n, t.eta[a][b], t.m_eff[a][b])}};
    }
  j["n_grains"] = s.n_grains;
  j["n_bottom_plate"] = s.bottom_end - s.bottom_begin;
  j["n_top_plate"] = s.top.end - s.top.begin;
  j["pressure_force"] = s.pressure_force;
  return j;
}

}  // namespace

DriveReport run_driven(const Params& P, const std::function<void(const char*, double, double)>& progress) {
  namespace fs = std::filesystem;
  fs::create_directories(P.output.dir);
  const std::string stem = (fs::path(P.output.dir) / P.output.prefix).string();

  DriveReport rep;
  System s = build_stick_slip(P);
  auto engine = make_engine(P.integrate.engine, engine_config_for(P));
  rep.prepare = prepare_packing(s, *engine, P, [&](double t) { if (progress) progress("prepare", t, P.prepare.t_max); });
  start_drive(s, *engine, P);

  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  const std::vector<std::string> meta = {"granref " GRANREF_VERSION " run: driven stick-slip; parameters in " +
                                         P.output.prefix + ".json",
                                         "energies in k_m d^2; E_total = K_grains + K_plate + U_elastic + U_spring + "
                                         "U_pressure + D - W_drive; residual = E_total - E0"};
  TsvWriter series(stem + ".series.tsv", meta,
                   {"t", "X", "VX", "Z", "VZ", "X_end", "F_spring", "K_grains", "K_plate", "U_elastic", "U_spring",
                    "U_pressure", "D", "W_drive", "E_total", "residual", "n_contacts", "max_overlap"});
  TsvWriter slips(stem + ".slips.tsv", {"granref " GRANREF_VERSION " slip catalogue; S = plate displacement"},
                  {"index", "t_start", "t_s", "duration", "S", "stress_drop", "F_before", "F_after"});
  std::unique_ptr<LammpsDumpWriter> dump;
  if (P.run.dump_every > 0) dump = std::make_unique<LammpsDumpWriter>(stem + ".dump");

  auto spring_force = [&] { return s.k_m * (s.X_end - s.top.X); };
  auto sample = [&] {
    const Ledger l = ledger(s);
    series.row({s.t, s.top.X, s.top.VX, s.top.Z, s.top.VZ, s.X_end, spring_force(), l.K_grains, l.K_plate,
                l.U_elastic, l.U_spring, l.U_pressure, l.D, l.W_drive, l.E_total, l.residual,
                double(s.last.n_contacts), s.last.max_overlap});
  };
  const long long sample_steps = std::max<long long>(1, std::llround(P.run.sample_every / cfg.dt));
  const long long dump_steps = P.run.dump_every > 0 ? std::max<long long>(1, std::llround(P.run.dump_every / cfg.dt)) : 0;
  const long long progress_steps = std::max<long long>(1, std::llround(1.0 / cfg.dt));
  const long long n_steps = std::llround(P.run.t_max / cfg.dt);

  SlipDetector detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly);
  sample();
  if (dump) dump->frame(s);
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    while (s.step < n_steps) {
      velocity_verlet_step(s, *engine, cfg);
      if (auto slip = detector.update(s.t, s.top.X, s.top.VX, spring_force())) {
        slips.row({double(slip->index), slip->t_start, slip->t_s, slip->duration, slip->S, slip->stress_drop,
                   slip->F_before, slip->F_after});
        slips.flush();
        if (P.run.stop_after_slips > 0 && int(detector.slips().size()) >= P.run.stop_after_slips) break;
      }
      if (s.step % sample_steps == 0) sample();
      if (dump_steps && s.step % dump_steps == 0) dump->frame(s);
      if (progress && s.step % progress_steps == 0) progress("drive", s.t, P.run.t_max);
    }
  } catch (const InstabilityError& e) {
    rep.error = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (s.step % sample_steps != 0 || !rep.error.empty()) sample();  // the last state is always in the series

  rep.slips = detector.slips();
  rep.ongoing = detector.ongoing(s.t, s.top.X, spring_force());
  rep.t_end = s.t;
  rep.steps = s.step;
  rep.wall_seconds = wall;
  rep.seconds_per_particle_step = s.step > 0 ? wall / (double(s.step) * double(s.p.size())) : 0.0;

  nlohmann::json j;
  j["granref_version"] = GRANREF_VERSION;
  j["command"] = "run";
  j["parameters"] = params_to_json(P);
  j["derived"] = derived_json(s, P);
  j["prepare"] = {{"t", rep.prepare.t}, {"K_per_grain", rep.prepare.K_per_grain}, {"Z_top", rep.prepare.Z_top},
                  {"gap", rep.prepare.gap}};
  j["outcome"] = {{"t_end", rep.t_end}, {"steps", rep.steps}, {"wall_seconds", rep.wall_seconds},
                  {"seconds_per_particle_step", rep.seconds_per_particle_step},
                  {"status", rep.error.empty() ? "completed" : "unstable"}, {"error", rep.error},
                  {"final_residual", ledger(s).residual}};
  j["slips"] = nlohmann::json::array();
  for (const auto& sl : rep.slips) j["slips"].push_back(slip_json(sl));
  if (rep.ongoing) j["ongoing_slip"] = slip_json(*rep.ongoing);

  series.commit();
  slips.commit();
  if (dump) dump->commit();
  write_json_atomic(stem + ".json", j);
  rep.files = {series.path(), slips.path(), stem + ".json"};
  if (dump) rep.files.push_back(stem + ".dump");
  return rep;
}

}  // namespace granref
