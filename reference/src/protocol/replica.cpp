#include "granref/protocol/state.hpp"
#include "granref/protocol/replica.hpp"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granref/integrate/integrator.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/observe/cages.hpp"
#include "granref/observe/log_bins.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/observe/metadata.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/protocol/resumable_run.hpp"
#include "granref/protocol/stop.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {
namespace {

// Quantities of the log bins, in the order of LogBins' columns.
// K is the grains' translational kinetic energy (the paper's, and what is
// fitted); with friction the rotational one is binned beside it.
enum Q_ : std::size_t { tau_mean, K, K_rattlers, K_backbone, K_plate, VX, dX, U_backbone, n_rattlers,
                        sigma_U, dK, K_dK, n_coll, K_rot, K_rot_rattlers, K_rot_backbone, n_contacts, n_sliding,
                        n_near_limit, n_quantities };
// Columns of <prefix>.rattlers.tsv, one row per re-classification.
const std::vector<std::string> kRattlerColumns = {"t", "tau", "n_samples", "n_rattlers", "fraction", "n_changed",
                                                  "jaccard", "K_share"};
const std::vector<std::string> kQuantities = {"tau_mean", "K", "K_rattlers", "K_backbone", "K_plate", "VX", "dX",
                                              "U_backbone", "n_rattlers", "sigma_U", "dK", "K_dK", "n_coll",
                                              "K_rot", "K_rot_rattlers", "K_rot_backbone", "n_contacts",
                                              "n_sliding", "n_near_limit"};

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

// Everything the evolution loop carries from one step to the next besides the
// System, the bins, the contact window and the slip detector: what a rolling
// checkpoint holds so that a resumed replica writes the uninterrupted one's
// outputs byte for byte.
struct LoopState {
  long long k = 0, n_steps = 0;  // steps done, steps from t_c to tau_max
  double X_c = 0, X_mid = 0, K_prev = 0, tau_prev = 0;
  double U_sum = 0, U_sum2 = 0;
  long long U_n = 0;
  double speed_first = 0, speed_last = 0;
  long long n_first = 0, n_last = 0;
  long long collisions = 0;  // onsets of rattler contacts in the current interval dtau
  int current_rattlers = 0;
  double sum_fraction = 0, sum_jaccard = 0;
  double decade_of_last_snapshot = 0;
  double wall_before = 0;  // seconds spent by earlier invocations
  int n_classifications = 0;
  double end_rattler_fraction = 0, end_K_share = 0, min_jaccard = 1, plate_max_displacement = 0;
  std::vector<int> is_rattler;  // the latest completed classification
  std::vector<std::pair<int, int>> prev_rattler_contacts;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LoopState, k, n_steps, X_c, X_mid, K_prev, tau_prev, U_sum, U_sum2, U_n,
                                   speed_first, speed_last, n_first, n_last, collisions, current_rattlers,
                                   sum_fraction, sum_jaccard, decade_of_last_snapshot, wall_before,
                                   n_classifications, end_rattler_fraction, end_K_share, min_jaccard,
                                   plate_max_displacement, is_rattler, prev_rattler_contacts)

// The replica's identity, from its start protocol (a start checkpoint's, or
// the one a rolling checkpoint carries).
std::vector<int> read_start(const nlohmann::json& j, std::size_t n_particles, Params& P, ReplicaReport& rep) {
  rep.slip = j.at("slip").get<Slip>();
  rep.t_s = rep.slip.t_s;
  rep.delta = P.replica.delta = j.at("delta");
  rep.Q = P.replica.Q = j.at("Q");
  rep.classification_window = j.at("classification_window");
  rep.window_samples = j.at("window_samples");
  rep.K_before_rescale = j.at("K_before_rescale");
  rep.K_after_rescale = j.at("K_after_rescale");
  std::vector<int> is_rattler(n_particles, 0);
  for (int i : j.at("rattlers").get<std::vector<int>>()) is_rattler.at(std::size_t(i)) = 1;
  return is_rattler;
}

// Steps 1-2 from a driven run's slip checkpoint: drive on to t_c sampling
// the contacts of the last window, classify, freeze the spring end, rescale
// the rattlers by Q, write <stem>.start.ckpt; returns its protocol.
nlohmann::json start_from_slip(Checkpoint& c, Engine& engine, Integrator& integ, const Params& P,
                               const std::string& stem, ReplicaReport& rep, std::vector<int>& is_rattler) {
  System& s = c.system;
  const StepConfig& cfg = integ.config();
  Cadence cadence(cfg.dt);
  const long long window_steps = cadence.steps_of(P.rattler.window);
  const long long contact_steps = cadence.steps_of(P.rattler.sample_every);
  const int z_min = rattler_min_contacts(P);
  nlohmann::json start_proto;
  rep.slip = c.protocol.at("slip").get<Slip>();
  rep.t_s = rep.slip.t_s;
  rep.delta = P.replica.delta;
  rep.Q = P.replica.Q;
  if (!(rep.delta < P.replica.tau_max))
    throw CaseError(fmt::format("replica.delta = {} must be below replica.tau_max = {}", rep.delta, P.replica.tau_max));
  // 1. Keep driving to t_c, sampling contacts over the last window.
  const long long n_pre = std::llround(rep.delta / cfg.dt);
  PersistentContacts window;
  cadence.each_step([&](long long k) {
    const long long left = n_pre - k;
    if (left < window_steps && left % contact_steps == 0) window.add_sample(engine.contact_pairs(s.p));
  });
  long long k = 0;
  cadence.run(k, n_pre, [&] { integ.step(s, engine); });
  if (window.n_samples() == 0) window.add_sample(engine.contact_pairs(s.p));  // Delta = 0: the contacts at t_c
  rep.window_samples = window.n_samples();
  rep.classification_window = std::min(P.rattler.window, double(n_pre) * cfg.dt);
  is_rattler = classify_rattlers(s.p.body, window.persistent(P.rattler.persistence), z_min);
  // 2. Freeze the spring end, rescale the rattlers.
  s.V_d = 0.0;
  rep.K_before_rescale = kinetic_energy_grains(s);
  rescale_rattlers(s, is_rattler, rep.Q);
  rep.K_after_rescale = kinetic_energy_grains(s);
  integ.synchronize(s, engine);  // the ledger reads s.last
  reset_ledger(s);
  start_proto = protocol_record(CheckpointKind::replica_start,
                                {{"slip", rep.slip}, {"delta", rep.delta}, {"Q", rep.Q},
                                 {"rattlers", rattler_indices(is_rattler)}, {"classification_window", rep.classification_window},
                                 {"window_samples", rep.window_samples}, {"K_before_rescale", rep.K_before_rescale},
                                 {"K_after_rescale", rep.K_after_rescale}});
  write_checkpoint(stem + ".start.ckpt", s, P, start_proto);  // forces current: synchronized above
  return start_proto;
}

// Step 6: the cages of the last classification's rattlers (docs/protocol.md "Cages").
nlohmann::json cages_json(const System& s, const std::vector<int>& is_rattler, ReplicaReport& rep) {
  std::vector<double> cage_volumes;
  int open_cages = 0, unresolved_cages = 0;
  double cage_rel_error = 0.0;  // over the resolved cages
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    if (!is_rattler[i]) continue;
    const Cage cg = cage_of(s, i, is_rattler);
    if (cg.open) { ++open_cages; continue; }
    cage_volumes.push_back(cg.free_volume);
    if (cg.resolved) cage_rel_error = std::max(cage_rel_error, cg.rel_error);
    else ++unresolved_cages;  // not converged at the finest grid: a grain wedged in place
  }
  std::sort(cage_volumes.begin(), cage_volumes.end());
  rep.cages_closed = int(cage_volumes.size());
  rep.cages_open = open_cages;
  auto quantile = [&](double q) {
    return cage_volumes.empty() ? NAN : cage_volumes[std::size_t(std::llround(q * double(cage_volumes.size() - 1)))];
  };
  rep.cage_free_volume_median = quantile(0.5);
  return {{"n_closed", cage_volumes.size()}, {"n_open", open_cages},
          {"free_volume_q25", quantile(0.25)}, {"free_volume_median", rep.cage_free_volume_median},
          {"free_volume_q75", quantile(0.75)}, {"free_volume_max", cage_volumes.empty() ? NAN : cage_volumes.back()},
          {"n_unresolved", unresolved_cages}, {"max_rel_error", cage_rel_error}, {"free_volumes", cage_volumes}};
}

// The log bins as <stem>.bins.tsv (docs/protocol.md "Replicas" lists the columns).
std::string write_bins(const std::string& stem, const LogBins& bins, bool friction, const Params& P) {
  std::vector<std::string> columns = {"tau_lo", "tau_hi", "tau_mean", "n", "K", "K_sem", "K_rattlers", "K_backbone",
                                      "K_plate", "VX", "dX", "U_backbone", "n_rattlers", "n_sigma", "sigma_U", "n_dK",
                                      "dK", "K_dK", "n_coll"};
  // With friction: the rotational energies and the contacts' state (the backbone's
  // yielding: how many contacts slide, how many are near their Coulomb limit).
  if (friction)
    columns.insert(columns.end(), {"K_rot", "K_rot_rattlers", "K_rot_backbone", "n_contacts", "n_sliding", "n_near_limit"});
  TsvWriter out(stem + ".bins.tsv",
                {"granref " GRANREF_VERSION " replica: log bins of tau = t - t_s, " +
                     std::to_string(P.replica.bins_per_decade) + " per decade; parameters in " + P.output.prefix +
                     ".json",
                 "n: samples behind K..n_rattlers; n_sigma: windows of t_ave behind sigma_U; n_dK: intervals dtau "
                 "behind dK, K_dK and n_coll (dK = K(tau+dtau) - K(tau), K_dK = K(tau), n_coll = collisions of "
                 "rattlers, i.e. onsets of their contacts, in the interval); energies in k_m d^2; K is "
                 "translational, K_rot (with friction) the grains' rotational kinetic energy; n_contacts, n_sliding, "
                 "n_near_limit: contacts, those at the Coulomb limit, those above 0.9 of it (sample means)"},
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
    if (friction)
      row.insert(row.end(), {st(K_rot).mean, st(K_rot_rattlers).mean, st(K_rot_backbone).mean, st(n_contacts).mean,
                             st(n_sliding).mean, st(n_near_limit).mean});
    out.row(row);
  }
  out.commit();
  return out.path();
}

// The report's figures from the loop's accumulators and the final state.
void summarize(const LoopState& L, const System& s, ReplicaReport& rep) {
  rep.n_classifications = L.n_classifications;
  rep.end_rattler_fraction = L.end_rattler_fraction;
  rep.end_K_share = L.end_K_share;
  rep.min_jaccard = L.min_jaccard;
  rep.plate_max_displacement = L.plate_max_displacement;
  rep.plate_dX_first_half = std::abs(L.X_mid - L.X_c);
  rep.plate_dX_second_half = std::abs(s.top.X - L.X_mid);
  rep.plate_mean_speed_first_quarter = L.n_first ? L.speed_first / double(L.n_first) : 0.0;
  rep.plate_mean_speed_last_quarter = L.n_last ? L.speed_last / double(L.n_last) : 0.0;
  if (rep.n_classifications) {
    rep.mean_rattler_fraction = L.sum_fraction / rep.n_classifications;
    rep.mean_jaccard = L.sum_jaccard / rep.n_classifications;
  }
}

// <prefix>.json: parameters, derived constants, slip, replica, rattlers, cages, plate, outcome.
nlohmann::json replica_json(const std::string& path, const Params& P, System& s, const ReplicaReport& rep,
                            const nlohmann::json& cages, Integrator& integ, Engine& engine) {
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
                   {"z_min", rattler_min_contacts(P)}, {"n_classifications", rep.n_classifications}, {"mean_fraction", rep.mean_rattler_fraction},
                   {"mean_jaccard", rep.mean_jaccard}, {"min_jaccard", rep.min_jaccard},
                   {"end_fraction", rep.end_rattler_fraction}, {"end_K_share", rep.end_K_share}};
  j["cages"] = cages;
  j["plate"] = {{"V_start", rep.plate_V_start}, {"max_displacement", rep.plate_max_displacement},
                {"dX_first_half", rep.plate_dX_first_half}, {"dX_second_half", rep.plate_dX_second_half},
                {"mean_speed_first_quarter", rep.plate_mean_speed_first_quarter},
                {"mean_speed_last_quarter", rep.plate_mean_speed_last_quarter},
                {"slips_during_replica", rep.slips_during}};
  if (rep.error.empty()) integ.synchronize(s, engine);  // the ledger reads s.last
  j["outcome"] = {{"status", rep.error.empty() ? "completed" : "unstable"}, {"error", rep.error},
                  {"tau_end", rep.tau_end}, {"steps", rep.steps}, {"K_end", rep.K_end},
                  {"wall_seconds", rep.wall_seconds}, {"wall_seconds_per_decade", rep.wall_seconds_per_decade},
                  {"final_residual", ledger(s).residual}};
  return j;
}

// What the evolution loop carries besides the System: the log bins, the
// contact window, the slip detector, the loop state and its ResumableRun (the
// .partial outputs). A rolling checkpoint holds all of it.
struct ReplicaLoop {
  ReplicaLoop(const Params& P, ResumableRun r)
      : bins(P.replica.bins_per_decade, kQuantities),
        detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly), run(std::move(r)) {}
  LogBins bins;
  PersistentContacts window;
  SlipDetector detector;
  LoopState L;
  ResumableRun run;  // the classifications table (table 0) and the snapshots
};

std::vector<TableSpec> replica_tables() {
  return {{"rattlers",
           {"granref " GRANREF_VERSION " replica: rattler classification at the end of each "
            "window W; n_changed and jaccard compare with the previous one"},
           kRattlerColumns}};
}

// The loop of a replica's rolling checkpoint (its protocol record pr), with
// its outputs reopened at the byte counts it recorded.
ReplicaLoop restored_loop(const nlohmann::json& pr, const Params& P, const std::string& stem) {
  const LoopState L = pr.at("loop").get<LoopState>();
  ReplicaLoop r(P, ResumableRun(CheckpointKind::replica_running, stem, replica_tables(), P.replica.snapshots,
                                pr.at("outputs"), L.wall_before));
  r.L = L;
  r.bins.restore(pr.at("bins"));
  r.window.restore(pr.at("window").at("counts").get<std::vector<std::pair<std::uint64_t, int>>>(),
                   pr.at("window").at("n_samples").get<int>());
  r.detector.restore(state_from_json(pr.at("detector")));
  return r;
}

// A fresh loop at t_c (state s, classification is_rattler), with new outputs.
ReplicaLoop fresh_loop(const System& s, Engine& engine, const Params& P, const ReplicaReport& rep,
                       const std::vector<int>& is_rattler, const std::string& stem, double dt) {
  ReplicaLoop r(P, ResumableRun(CheckpointKind::replica_running, stem, replica_tables(), P.replica.snapshots));
  LoopState& L = r.L;
  L.n_steps = std::max<long long>(0, std::llround((P.replica.tau_max - (s.t - rep.t_s)) / dt));
  L.X_c = L.X_mid = s.top.X;
  L.K_prev = kinetic_energy_grains(s);
  L.tau_prev = s.t - rep.t_s;
  L.current_rattlers = rep.at_start.n_rattlers;
  L.is_rattler = is_rattler;
  L.prev_rattler_contacts = rattler_contacts(engine.contact_pairs(s.p), is_rattler);
  L.decade_of_last_snapshot = std::floor(std::log10(std::max(s.t - rep.t_s, dt)));
  return r;
}

// Where a replica starts, by its checkpoint's kind: at a driven run's slip end
// (steps 1-2: the slip's end, the approach to t_c, classification and
// rescaling), at its own start state, or (resuming) at the start its rolling
// checkpoint carries. Returns the start protocol; fills is_rattler (at t_c)
// and the replica's identity in rep and P.replica.
nlohmann::json choose_start(const std::string& path, Checkpoint& c, Engine& engine, Integrator& integ, Params& P,
                            const std::string& stem, ReplicaReport& rep, std::vector<int>& is_rattler) {
  const std::optional<CheckpointKind> kind = kind_of(c.protocol);
  if (kind == CheckpointKind::driven) {
    if (!c.protocol.contains("slip"))
      throw CheckpointError(path + ": a rolling checkpoint, not one at a slip end (use <prefix>.slip-NNNN.ckpt)");
    return start_from_slip(c, engine, integ, P, stem, rep, is_rattler);
  }
  if (kind == CheckpointKind::replica_start || kind == CheckpointKind::replica_running) {
    const nlohmann::json start = kind == CheckpointKind::replica_start ? c.protocol : c.protocol.at("start");
    is_rattler = read_start(start, c.system.p.size(), P, rep);
    return start;
  }
  if (kind == CheckpointKind::replica_end)
    throw CheckpointError(path + ": the end state of a finished replica (its outputs are whole): nothing to resume");
  throw CheckpointError(path + ": checkpoint kind " + kind_text(c.protocol) + " cannot start a replica");
}

// Step 7, a finished (or unstable) replica's outputs: the bins, the
// classifications and snapshots made whole, the metadata; and when it
// finished, its end state (for later measurements), its rolling checkpoint
// removed.
void write_outputs(const std::string& path, const std::string& stem, const Params& P, System& s, ReplicaLoop& loop,
                   const nlohmann::json& start_proto, const nlohmann::json& cages, Integrator& integ, Engine& engine,
                   ReplicaReport& rep) {
  namespace fs = std::filesystem;
  rep.files.push_back(write_bins(stem, loop.bins, s.contact.friction(), P));
  for (const std::string& f : loop.run.commit()) rep.files.push_back(f);
  write_json_atomic(stem + ".json", replica_json(path, P, s, rep, cages, integ, engine));
  rep.files.push_back(stem + ".json");
  if (rep.error.empty()) {
    write_checkpoint(stem + ".end.ckpt", s, P,
                     protocol_record(CheckpointKind::replica_end, {{"start", start_proto}, {"t_c", rep.t_c},
                                                                   {"rattlers", rattler_indices(loop.L.is_rattler)}}));
    rep.files.push_back(stem + ".end.ckpt");
    fs::remove(stem + ".latest.ckpt");
  }
}
}  // namespace

ReplicaReport run_replica(const std::string& path, const Params& settings,
                          const std::function<void(double, double)>& progress) {
  namespace fs = std::filesystem;
  Checkpoint c = load_checkpoint(path);
  const std::optional<CheckpointKind> kind = kind_of(c.protocol);
  const bool resuming = kind == CheckpointKind::replica_running;
  Params P = c.params;  // the physics is the checkpoint's; a resumed replica keeps its own settings too
  if (!resuming) {
    P.replica = settings.replica;
    P.rattler = settings.rattler;
    // Its own step from the slip end on; the start and rolling checkpoints
    // then carry it as their integrate.dt, so a resumed replica keeps it.
    if (P.replica.dt > 0) P.integrate.dt = P.replica.dt;
  }
  P.output = settings.output;
  validate_replica(P, "replica settings");
  check_steps_per_contact(P);
  System& s = c.system;
  auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  auto integ = make_integrator(parse_method(P.integrate.method), cfg, P.integrate.tolerance);
  integ->assume_forces_current();  // a checkpoint holds the forces of its state
  Cadence cadence(cfg.dt);
  const long long window_steps = cadence.steps_of(P.rattler.window);
  const long long contact_steps = cadence.steps_of(P.rattler.sample_every);
  const int z_min = rattler_min_contacts(P);  // P.contact is the checkpoint's

  fs::create_directories(P.output.dir);
  const std::string stem = (fs::path(P.output.dir) / P.output.prefix).string();
  const std::string latest = stem + ".latest.ckpt";
  ReplicaReport rep;
  std::vector<int> is_rattler;  // at t_c
  const nlohmann::json start_proto = choose_start(path, c, *engine, *integ, P, stem, rep, is_rattler);
  rep.t_c = resuming ? c.protocol.at("t_c").get<double>() : s.t;
  rep.at_start = compare_classifications(is_rattler, is_rattler, s.n_grains);
  rep.plate_V_start = resuming ? c.protocol.at("plate_V_start").get<double>() : s.top.VX;
  rep.files.push_back(stem + ".start.ckpt");

  // 3. Evolve with V_d = 0 to tau_max: the loop's carried state, restored
  // from the rolling checkpoint or fresh at t_c.
  ReplicaLoop loop = resuming ? restored_loop(c.protocol, P, stem) : fresh_loop(s, *engine, P, rep, is_rattler, stem, cfg.dt);
  if (!resuming) fs::remove(latest);  // a stale rolling checkpoint would point into other outputs
  LogBins& bins = loop.bins;
  PersistentContacts& window = loop.window;
  SlipDetector& detector = loop.detector;
  LoopState& L = loop.L;
  ResumableRun& run = loop.run;
  TsvWriter& classifications = run.table(0);
  auto snapshot = [&] {
    if (!run.vtu()) return;
    run.vtu()->frame(s, s.t - rep.t_s, &L.is_rattler, "rattler");
    run.dump()->frame(s);
  };
  const long long n_steps = L.n_steps;
  const bool friction = s.contact.friction();
  auto spring_force = [&] { return s.k_m * (s.X_end - s.top.X); };
  auto rolling_checkpoint = [&] {
    LoopState saved = L;
    saved.wall_before = run.wall_seconds();
    run.checkpoint(latest, s, P, *integ, *engine,
                   {{"start", start_proto}, {"t_c", rep.t_c}, {"plate_V_start", rep.plate_V_start},
                    {"loop", saved}, {"bins", bins.state()},
                    {"window", {{"counts", window.counts()}, {"n_samples", window.n_samples()}}},
                    {"detector", state_to_json(detector.state())}});
  };
  // The loop's tasks, in the order of their outputs (cadence.hpp); the
  // contacts of a step are found once, by the first task that needs them.
  double tau = 0.0;
  std::vector<std::pair<int, int>> contacts;
  bool have_contacts = false;
  auto get_contacts = [&]() -> const std::vector<std::pair<int, int>>& {
    if (!have_contacts) { contacts = engine->contact_pairs(s.p); have_contacts = true; }
    return contacts;
  };
  cadence
      .each_step([&](long long) {
        tau = s.t - rep.t_s;
        have_contacts = false;
        detector.update(s.t, s.top.X, s.top.VX, spring_force());
      })
      .every(contact_steps, [&](long long) { window.add_sample(get_contacts()); })
      .every(cadence.steps_or_never(P.replica.collision_sample_every), [&](long long) {
        auto now = rattler_contacts(get_contacts(), L.is_rattler);  // both sorted: count what is new
        std::vector<std::pair<int, int>> onsets;
        std::set_difference(now.begin(), now.end(), L.prev_rattler_contacts.begin(), L.prev_rattler_contacts.end(),
                            std::back_inserter(onsets));
        L.collisions += (long long)onsets.size();
        L.prev_rattler_contacts = std::move(now);
      })
      .every(cadence.steps_of(P.replica.sample_every), [&](long long k) {
        const double Kr = kinetic_energy_of(s, L.is_rattler, GrainSet::rattlers);
        const double Kb = kinetic_energy_of(s, L.is_rattler, GrainSet::backbone);
        const double U = backbone_elastic_energy(s, get_contacts(), L.is_rattler);
        bins.add(tau, tau_mean, tau);
        bins.add(tau, K, Kr + Kb);
        bins.add(tau, K_rattlers, Kr);
        bins.add(tau, K_backbone, Kb);
        bins.add(tau, K_plate, 0.5 * s.top.M * (s.top.VX * s.top.VX + s.top.VZ * s.top.VZ));
        bins.add(tau, VX, s.top.VX);
        bins.add(tau, dX, s.top.X - L.X_c);
        bins.add(tau, U_backbone, U);
        bins.add(tau, n_rattlers, double(L.current_rattlers));
        if (friction) {
          bins.add(tau, K_rot, rotational_energy_grains(s));
          bins.add(tau, K_rot_rattlers, rotational_energy_of(s, L.is_rattler, GrainSet::rattlers));
          bins.add(tau, K_rot_backbone, rotational_energy_of(s, L.is_rattler, GrainSet::backbone));
          bins.add(tau, n_contacts, double(s.last.n_contacts));  // of the step's force evaluation
          bins.add(tau, n_sliding, double(s.last.n_sliding));
          bins.add(tau, n_near_limit, double(s.last.n_near_limit));
        }
        L.U_sum += U; L.U_sum2 += U * U; ++L.U_n;
        if (4 * k <= n_steps) { L.speed_first += std::abs(s.top.VX); ++L.n_first; }
        if (4 * k > 3 * n_steps) { L.speed_last += std::abs(s.top.VX); ++L.n_last; }
      })
      .every(cadence.steps_of(P.replica.t_ave), [&](long long) {  // sigma of U over the window just closed (Fig. 7)
        if (L.U_n >= 2) {
          const double mean = L.U_sum / double(L.U_n);
          const double var = std::max(0.0, (L.U_sum2 - double(L.U_n) * mean * mean) / double(L.U_n - 1));
          bins.add(tau - 0.5 * P.replica.t_ave > 0 ? tau - 0.5 * P.replica.t_ave : tau, sigma_U, std::sqrt(var));
        }
        L.U_sum = L.U_sum2 = 0.0;
        L.U_n = 0;
      })
      .every(cadence.steps_of(P.replica.dtau), [&](long long) {  // Delta K over dtau, at the interval's start (Fig. 4)
        const double K_now = kinetic_energy_grains(s);
        if (L.tau_prev > 0) {  // with delta = 0 the first interval starts at tau = 0, which no log bin holds
          bins.add(L.tau_prev, dK, K_now - L.K_prev);
          bins.add(L.tau_prev, K_dK, L.K_prev);
          if (P.replica.collision_sample_every > 0) bins.add(L.tau_prev, n_coll, double(L.collisions));
        }
        L.collisions = 0;
        L.K_prev = K_now;
        L.tau_prev = tau;
      })
      .every(window_steps, [&](long long) {  // re-classify on the window just completed
        const auto next = classify_rattlers(s.p.body, window.persistent(P.rattler.persistence), z_min);
        const RattlerStats st = compare_classifications(L.is_rattler, next, s.n_grains);
        const double Kr = kinetic_energy_of(s, next, GrainSet::rattlers), Kt = kinetic_energy_grains(s);
        classifications.row({s.t, tau, double(window.n_samples()), double(st.n_rattlers), st.fraction,
                              double(st.n_changed), st.jaccard, Kt > 0 ? Kr / Kt : 0.0});
        ++L.n_classifications;
        L.end_rattler_fraction = st.fraction;
        L.end_K_share = Kt > 0 ? Kr / Kt : 0.0;
        L.sum_fraction += st.fraction;
        L.sum_jaccard += st.jaccard;
        L.min_jaccard = std::min(L.min_jaccard, st.jaccard);
        L.is_rattler = next;
        L.current_rattlers = st.n_rattlers;
        L.prev_rattler_contacts = rattler_contacts(get_contacts(), L.is_rattler);  // no false onsets from the switch
        window.clear();
      })
      .each_step([&](long long k) {
        if (2 * k == n_steps || 2 * k == n_steps + 1) L.X_mid = s.top.X;
        L.plate_max_displacement = std::max(L.plate_max_displacement, std::abs(s.top.X - L.X_c));
        if (run.vtu() && std::floor(std::log10(tau)) > L.decade_of_last_snapshot) {  // first step into a new decade
          L.decade_of_last_snapshot = std::floor(std::log10(tau));
          snapshot();
        }
      })
      // After every output of this step, so that a resumed loop goes on with the next one.
      .every(cadence.steps_or_never(P.replica.checkpoint_every), [&](long long k) {
        if (k < n_steps) rolling_checkpoint();
      })
      .every(2000, [&](long long) { if (progress) progress(tau, P.replica.tau_max); });
  if (!resuming) snapshot();
  // After an instability the last rolling checkpoint stays: the last good state.
  rep.error = ResumableRun::run_loop(cadence, L.k, n_steps, [&] { integ->step(s, *engine); },
                                     [] { return stop_requested(); });
  if (rep.error.empty() && L.k < n_steps) {  // stopped by a request, after step L.k and all its outputs
    rolling_checkpoint();
    rep.interrupted = true;
    rep.wall_seconds = run.wall_seconds();
    rep.tau_end = s.t - rep.t_s;
    rep.files = {latest};
    return rep;
  }
  rep.wall_seconds = run.wall_seconds();
  rep.steps = s.step;
  rep.K_end = kinetic_energy_grains(s);
  rep.slips_during = detector.slips();
  if (auto ongoing = detector.ongoing(s.t, s.top.X, spring_force())) rep.slips_during.push_back(*ongoing);
  rep.tau_end = s.t - rep.t_s;
  summarize(L, s, rep);
  const double tau0 = std::max(rep.delta, P.replica.sample_every);
  const double decades = std::log10((s.t - rep.t_s) / tau0);
  rep.wall_seconds_per_decade = decades > 0 ? rep.wall_seconds / decades : 0.0;
  if (run.vtu()) snapshot();

  write_outputs(path, stem, P, s, loop, start_proto, cages_json(s, L.is_rattler, rep), *integ, *engine, rep);
  return rep;
}

}  // namespace granref
