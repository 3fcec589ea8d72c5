#include "granref/protocol/replica.hpp"

#include <algorithm>
#include <iterator>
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
#include "granref/observe/log_bins.hpp"
#include "granref/protocol/metadata.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {
namespace {

// Quantities of the log bins, in the order of LogBins' columns.
// K is the grains' translational kinetic energy (the paper's, and what is
// fitted); with friction the rotational one is binned beside it.
enum Q_ : std::size_t { tau_mean, K, K_rattlers, K_backbone, K_plate, VX, dX, U_backbone, n_rattlers,
                        sigma_U, dK, K_dK, n_coll, K_rot, K_rot_rattlers, n_quantities };
const std::vector<std::string> kQuantities = {"tau_mean", "K", "K_rattlers", "K_backbone", "K_plate", "VX", "dX",
                                              "U_backbone", "n_rattlers", "sigma_U", "dK", "K_dK", "n_coll",
                                              "K_rot", "K_rot_rattlers"};

// Contacts that involve a rattler (collisions are their onsets).
std::vector<std::pair<int, int>> rattler_contacts(const std::vector<std::pair<int, int>>& contacts,
                                                  const std::vector<int>& is_rattler) {
  std::vector<std::pair<int, int>> out;
  for (const auto& c : contacts)
    if (is_rattler[c.first] || is_rattler[c.second]) out.push_back(c);
  return out;
}

std::vector<int> rattler_indices(const std::vector<int>& flag) {
  std::vector<int> out;
  for (std::size_t i = 0; i < flag.size(); ++i)
    if (flag[i]) out.push_back(int(i));
  return out;
}

}  // namespace

ReplicaReport run_replica(const std::string& path, const Params& settings,
                          const std::function<void(double, double)>& progress) {
  namespace fs = std::filesystem;
  Checkpoint c = read_checkpoint(path);
  const std::string kind = c.protocol.value("kind", "");
  Params P = c.params;  // the physics is the checkpoint's
  P.replica = settings.replica;
  P.rattler = settings.rattler;
  P.output = settings.output;
  validate_replica(P, "replica settings");
  System& s = c.system;
  auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  auto integ = make_integrator(parse_method(P.integrate.method), cfg, P.integrate.tolerance);
  integ->assume_forces_current();  // a checkpoint holds the forces of its state
  auto steps_of = [&](double time) { return std::max<long long>(1, std::llround(time / cfg.dt)); };
  const long long window_steps = steps_of(P.rattler.window), contact_steps = steps_of(P.rattler.sample_every);

  fs::create_directories(P.output.dir);
  const std::string stem = (fs::path(P.output.dir) / P.output.prefix).string();
  ReplicaReport rep;
  std::vector<int> is_rattler;
  nlohmann::json start_proto;
  if (kind == "driven") {
    if (!c.protocol.contains("slip"))
      throw CheckpointError(path + ": a rolling checkpoint, not one at a slip end (use <prefix>.slip-NNNN.ckpt)");
    rep.slip = c.protocol.at("slip").get<Slip>();
    rep.t_s = rep.slip.t_s;
    rep.delta = P.replica.delta;
    rep.Q = P.replica.Q;
    if (!(rep.delta < P.replica.tau_max))
      throw CaseError(fmt::format("replica.delta = {} must be below replica.tau_max = {}", rep.delta, P.replica.tau_max));
    // 1. Keep driving to t_c, sampling contacts over the last window.
    const long long n_pre = std::llround(rep.delta / cfg.dt);
    PersistentContacts window;
    for (long long k = 1; k <= n_pre; ++k) {
      integ->step(s, *engine);
      const long long left = n_pre - k;
      if (left < window_steps && left % contact_steps == 0) window.add_sample(engine->contact_pairs(s.p));
    }
    if (window.n_samples() == 0) window.add_sample(engine->contact_pairs(s.p));  // Delta = 0: the contacts at t_c
    rep.window_samples = window.n_samples();
    rep.classification_window = std::min(P.rattler.window, double(n_pre) * cfg.dt);
    is_rattler = classify_rattlers(s.p.body, window.persistent(P.rattler.persistence), P.rattler.min_contacts);
    // 2. Freeze the spring end, rescale the rattlers.
    s.V_d = 0.0;
    rep.K_before_rescale = kinetic_energy_grains(s);
    rescale_rattlers(s, is_rattler, rep.Q);
    rep.K_after_rescale = kinetic_energy_grains(s);
    integ->synchronize(s, *engine);  // the ledger reads s.last
    reset_ledger(s);
    start_proto = {{"kind", "replica_start"}, {"slip", rep.slip}, {"delta", rep.delta}, {"Q", rep.Q},
                   {"rattlers", rattler_indices(is_rattler)}, {"classification_window", rep.classification_window},
                   {"window_samples", rep.window_samples}, {"K_before_rescale", rep.K_before_rescale},
                   {"K_after_rescale", rep.K_after_rescale}};
    integ->synchronize(s, *engine);
    write_checkpoint(stem + ".start.ckpt", s, P, start_proto);
  } else if (kind == "replica_start") {
    const auto& j = c.protocol;
    rep.slip = j.at("slip").get<Slip>();
    rep.t_s = rep.slip.t_s;
    rep.delta = P.replica.delta = j.at("delta");
    rep.Q = P.replica.Q = j.at("Q");
    rep.classification_window = j.at("classification_window");
    rep.window_samples = j.at("window_samples");
    rep.K_before_rescale = j.at("K_before_rescale");
    rep.K_after_rescale = j.at("K_after_rescale");
    is_rattler.assign(s.p.size(), 0);
    for (int i : j.at("rattlers").get<std::vector<int>>()) is_rattler.at(std::size_t(i)) = 1;
    start_proto = j;
  } else {
    throw CheckpointError(path + ": checkpoint kind '" + kind + "' cannot start a replica");
  }
  rep.t_c = s.t;
  rep.at_start = compare_classifications(is_rattler, is_rattler, s.n_grains);
  rep.plate_V_start = s.top.VX;
  rep.files.push_back(stem + ".start.ckpt");

  // 3. Evolve with V_d = 0 to tau_max.
  LogBins bins(P.replica.bins_per_decade, kQuantities);
  TsvWriter classifications(stem + ".rattlers.tsv",
                            {"granref " GRANREF_VERSION " replica: rattler classification at the end of each window "
                             "W; n_changed and jaccard compare with the previous one"},
                            {"t", "tau", "n_samples", "n_rattlers", "fraction", "n_changed", "jaccard", "K_share"});
  std::unique_ptr<VtuSeriesWriter> vtu;
  std::unique_ptr<LammpsDumpWriter> dump;
  if (P.replica.snapshots) {
    vtu = std::make_unique<VtuSeriesWriter>(stem);
    dump = std::make_unique<LammpsDumpWriter>(stem + ".dump");
  }
  auto snapshot = [&] {
    if (!vtu) return;
    vtu->frame(s, s.t - rep.t_s, &is_rattler, "rattler");
    dump->frame(s);
  };
  const long long sample_steps = steps_of(P.replica.sample_every), dk_steps = steps_of(P.replica.dtau);
  const long long ave_steps = steps_of(P.replica.t_ave);
  const long long coll_steps = P.replica.collision_sample_every > 0 ? steps_of(P.replica.collision_sample_every) : 0;
  std::vector<std::pair<int, int>> prev_rattler_contacts = rattler_contacts(engine->contact_pairs(s.p), is_rattler);
  long long collisions = 0;  // onsets of rattler contacts in the current interval dtau
  const long long n_steps = std::max<long long>(0, std::llround((P.replica.tau_max - (s.t - rep.t_s)) / cfg.dt));
  const double X_c = s.top.X;
  const bool friction = s.contact.friction();
  double X_mid = X_c, K_prev = kinetic_energy_grains(s), tau_prev = s.t - rep.t_s;
  double U_sum = 0.0, U_sum2 = 0.0;
  long long U_n = 0;
  double speed_first = 0.0, speed_last = 0.0;
  long long n_first = 0, n_last = 0;
  SlipDetector detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly);
  auto spring_force = [&] { return s.k_m * (s.X_end - s.top.X); };
  PersistentContacts window;
  int current_rattlers = rep.at_start.n_rattlers;
  double sum_fraction = 0.0, sum_jaccard = 0.0;
  snapshot();
  double decade_of_last_snapshot = std::floor(std::log10(std::max(s.t - rep.t_s, cfg.dt)));
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    for (long long k = 1; k <= n_steps; ++k) {
      integ->step(s, *engine);
      const double tau = s.t - rep.t_s;
      detector.update(s.t, s.top.X, s.top.VX, spring_force());
      std::vector<std::pair<int, int>> contacts;
      bool have_contacts = false;
      auto get_contacts = [&]() -> const std::vector<std::pair<int, int>>& {
        if (!have_contacts) { contacts = engine->contact_pairs(s.p); have_contacts = true; }
        return contacts;
      };
      if (k % contact_steps == 0) window.add_sample(get_contacts());
      if (coll_steps && k % coll_steps == 0) {
        auto now = rattler_contacts(get_contacts(), is_rattler);  // both sorted: count what is new
        std::vector<std::pair<int, int>> onsets;
        std::set_difference(now.begin(), now.end(), prev_rattler_contacts.begin(), prev_rattler_contacts.end(),
                            std::back_inserter(onsets));
        collisions += (long long)onsets.size();
        prev_rattler_contacts = std::move(now);
      }
      if (k % sample_steps == 0) {
        const double Kr = kinetic_energy_of(s, is_rattler, 1), Kb = kinetic_energy_of(s, is_rattler, 0);
        const double U = backbone_elastic_energy(s, get_contacts(), is_rattler);
        bins.add(tau, tau_mean, tau);
        bins.add(tau, K, Kr + Kb);
        bins.add(tau, K_rattlers, Kr);
        bins.add(tau, K_backbone, Kb);
        bins.add(tau, K_plate, 0.5 * s.top.M * (s.top.VX * s.top.VX + s.top.VZ * s.top.VZ));
        bins.add(tau, VX, s.top.VX);
        bins.add(tau, dX, s.top.X - X_c);
        bins.add(tau, U_backbone, U);
        bins.add(tau, n_rattlers, double(current_rattlers));
        if (friction) {
          bins.add(tau, K_rot, rotational_energy_grains(s));
          bins.add(tau, K_rot_rattlers, rotational_energy_of(s, is_rattler, 1));
        }
        U_sum += U; U_sum2 += U * U; ++U_n;
        if (4 * k <= n_steps) { speed_first += std::abs(s.top.VX); ++n_first; }
        if (4 * k > 3 * n_steps) { speed_last += std::abs(s.top.VX); ++n_last; }
      }
      if (k % ave_steps == 0) {  // sigma of U over the window just closed (Fig. 7)
        if (U_n >= 2) {
          const double mean = U_sum / double(U_n);
          const double var = std::max(0.0, (U_sum2 - double(U_n) * mean * mean) / double(U_n - 1));
          bins.add(tau - 0.5 * P.replica.t_ave > 0 ? tau - 0.5 * P.replica.t_ave : tau, sigma_U, std::sqrt(var));
        }
        U_sum = U_sum2 = 0.0;
        U_n = 0;
      }
      if (k % dk_steps == 0) {  // Delta K over dtau, attributed to the interval's start (Fig. 4)
        const double K_now = kinetic_energy_grains(s);
        if (tau_prev > 0) {  // with delta = 0 the first interval starts at tau = 0, which no log bin holds
          bins.add(tau_prev, dK, K_now - K_prev);
          bins.add(tau_prev, K_dK, K_prev);
          if (coll_steps) bins.add(tau_prev, n_coll, double(collisions));
        }
        collisions = 0;
        K_prev = K_now;
        tau_prev = tau;
      }
      if (k % window_steps == 0) {  // re-classify on the window just completed
        const auto next = classify_rattlers(s.p.body, window.persistent(P.rattler.persistence), P.rattler.min_contacts);
        const RattlerStats st = compare_classifications(is_rattler, next, s.n_grains);
        const double Kr = kinetic_energy_of(s, next, 1), Kt = kinetic_energy_grains(s);
        classifications.row({s.t, tau, double(window.n_samples()), double(st.n_rattlers), st.fraction,
                             double(st.n_changed), st.jaccard, Kt > 0 ? Kr / Kt : 0.0});
        ++rep.n_classifications;
        rep.end_rattler_fraction = st.fraction;
        rep.end_K_share = Kt > 0 ? Kr / Kt : 0.0;
        sum_fraction += st.fraction;
        sum_jaccard += st.jaccard;
        rep.min_jaccard = std::min(rep.min_jaccard, st.jaccard);
        is_rattler = next;
        current_rattlers = st.n_rattlers;
        prev_rattler_contacts = rattler_contacts(get_contacts(), is_rattler);  // no false onsets from the switch
        window.clear();
      }
      if (2 * k == n_steps || 2 * k == n_steps + 1) X_mid = s.top.X;
      rep.plate_max_displacement = std::max(rep.plate_max_displacement, std::abs(s.top.X - X_c));
      if (vtu && std::floor(std::log10(tau)) > decade_of_last_snapshot) {  // first step into a new decade
        decade_of_last_snapshot = std::floor(std::log10(tau));
        snapshot();
      }
      if (progress && k % 2000 == 0) progress(tau, P.replica.tau_max);
    }
  } catch (const InstabilityError& e) {
    rep.error = e.what();
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rep.steps = s.step;
  rep.K_end = kinetic_energy_grains(s);
  rep.slips_during = detector.slips();
  if (auto ongoing = detector.ongoing(s.t, s.top.X, spring_force())) rep.slips_during.push_back(*ongoing);
  rep.tau_end = s.t - rep.t_s;
  rep.plate_dX_first_half = std::abs(X_mid - X_c);
  rep.plate_dX_second_half = std::abs(s.top.X - X_mid);
  rep.plate_mean_speed_first_quarter = n_first ? speed_first / double(n_first) : 0.0;
  rep.plate_mean_speed_last_quarter = n_last ? speed_last / double(n_last) : 0.0;
  if (rep.n_classifications) {
    rep.mean_rattler_fraction = sum_fraction / rep.n_classifications;
    rep.mean_jaccard = sum_jaccard / rep.n_classifications;
  }
  const double tau0 = std::max(rep.delta, P.replica.sample_every);
  const double decades = std::log10((s.t - rep.t_s) / tau0);
  rep.wall_seconds_per_decade = decades > 0 ? rep.wall_seconds / decades : 0.0;
  if (vtu) snapshot();

  // Outputs: the bins, the classifications, the metadata.
  {
    std::vector<std::string> columns = {"tau_lo", "tau_hi", "tau_mean", "n", "K", "K_sem", "K_rattlers", "K_backbone",
                                        "K_plate", "VX", "dX", "U_backbone", "n_rattlers", "n_sigma", "sigma_U", "n_dK",
                                        "dK", "K_dK", "n_coll"};
    if (friction) columns.insert(columns.end(), {"K_rot", "K_rot_rattlers"});  // frictionless bins as they always were
    TsvWriter out(stem + ".bins.tsv",
                  {"granref " GRANREF_VERSION " replica: log bins of tau = t - t_s, " +
                       std::to_string(P.replica.bins_per_decade) + " per decade; parameters in " + P.output.prefix +
                       ".json",
                   "n: samples behind K..n_rattlers; n_sigma: windows of t_ave behind sigma_U; n_dK: intervals dtau "
                   "behind dK, K_dK and n_coll (dK = K(tau+dtau) - K(tau), K_dK = K(tau), n_coll = collisions of "
                   "rattlers, i.e. onsets of their contacts, in the interval); energies in k_m d^2; K is "
                   "translational, K_rot (with friction) the grains' rotational kinetic energy"},
                  columns);
    for (int b : bins.bins()) {
      const auto st = [&](std::size_t q) { return bins.stat(b, q); };
      if (st(K).n == 0 && st(dK).n == 0 && st(sigma_U).n == 0) continue;
      std::vector<double> row = {bins.lower_edge(b), bins.upper_edge(b), st(tau_mean).mean, double(st(K).n),
                                 st(K).mean, st(K).sem, st(K_rattlers).mean, st(K_backbone).mean, st(K_plate).mean,
                                 st(VX).mean, st(dX).mean, st(U_backbone).mean, st(n_rattlers).mean,
                                 double(st(sigma_U).n), st(sigma_U).n ? st(sigma_U).mean : NAN, double(st(dK).n),
                                 st(dK).n ? st(dK).mean : NAN, st(dK).n ? st(K_dK).mean : NAN,
                                 st(n_coll).n ? st(n_coll).mean : NAN};
      if (friction) row.insert(row.end(), {st(K_rot).mean, st(K_rot_rattlers).mean});
      out.row(row);
    }
    out.commit();
    rep.files.push_back(out.path());
  }
  classifications.commit();
  rep.files.push_back(classifications.path());
  if (vtu) {
    dump->commit();
    rep.files.push_back(vtu->pvd_path());
    rep.files.push_back(stem + ".dump");
  }

  nlohmann::json j;
  j["granref_version"] = GRANREF_VERSION;
  j["command"] = "replica";
  j["source_checkpoint"] = path;
  j["parameters"] = params_to_json(P);
  j["derived"] = derived_json(s, P);
  j["slip"] = rep.slip;
  j["replica"] = {{"t_s", rep.t_s}, {"t_c", rep.t_c}, {"delta", rep.delta}, {"Q", rep.Q},
                  {"K_before_rescale", rep.K_before_rescale}, {"K_after_rescale", rep.K_after_rescale}};
  j["rattlers"] = {{"at_start", {{"n", rep.at_start.n_rattlers}, {"fraction", rep.at_start.fraction},
                                 {"window", rep.classification_window}, {"window_samples", rep.window_samples}}},
                   {"n_classifications", rep.n_classifications}, {"mean_fraction", rep.mean_rattler_fraction},
                   {"mean_jaccard", rep.mean_jaccard}, {"min_jaccard", rep.min_jaccard},
                   {"end_fraction", rep.end_rattler_fraction}, {"end_K_share", rep.end_K_share}};
  j["plate"] = {{"V_start", rep.plate_V_start}, {"max_displacement", rep.plate_max_displacement},
                {"dX_first_half", rep.plate_dX_first_half}, {"dX_second_half", rep.plate_dX_second_half},
                {"mean_speed_first_quarter", rep.plate_mean_speed_first_quarter},
                {"mean_speed_last_quarter", rep.plate_mean_speed_last_quarter},
                {"slips_during_replica", rep.slips_during}};
  if (rep.error.empty()) integ->synchronize(s, *engine);  // the ledger reads s.last
  j["outcome"] = {{"status", rep.error.empty() ? "completed" : "unstable"}, {"error", rep.error},
                  {"tau_end", rep.tau_end}, {"steps", rep.steps}, {"K_end", rep.K_end},
                  {"wall_seconds", rep.wall_seconds}, {"wall_seconds_per_decade", rep.wall_seconds_per_decade},
                  {"final_residual", ledger(s).residual}};
  write_json_atomic(stem + ".json", j);
  rep.files.push_back(stem + ".json");
  return rep;
}

}  // namespace granref
