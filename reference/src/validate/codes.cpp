// The codes `granref validate` can score: granref's own cell-list engine, in
// process, and LAMMPS and LIGGGHTS, fed the state as a data file and deck
// (io/lammps_export.hpp) and read back from their dump.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <utility>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>

#include <fmt/format.h>
#include <fstream>
#include <unordered_map>

#include "granref/protocol/state.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/lammps_export.hpp"
#include "granref/io/numbers.hpp"
#include "granref/io/output.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/io/lammps_dump.hpp"
#include "granref/validate/validate.hpp"
#include "granref/core/errors.hpp"

namespace granref::validation {

namespace fs = std::filesystem;

namespace {

class GranrefCode : public Code {
 public:
  std::string name() const override { return "granref"; }
  System advance(const System& s0, const Params& P, long long steps, const std::string&) override {
    return advance_on_engine("cell_list", s0, P, steps);
  }
  std::vector<PlateSample> drive(const System& s0, const Params& P, long long steps, long long every,
                                 const std::string&) override {
    return drive_on_engine("cell_list", s0, P, steps, every);
  }
};

// The program named by bin: a path that must be an executable file, or a name found on PATH.
std::string resolve_program(const std::string& bin) {
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    const auto st = fs::status(p, ec);
    return !ec && fs::is_regular_file(st) && (st.permissions() & fs::perms::owner_exec) != fs::perms::none;
  };
  if (bin.find('/') != std::string::npos) {
    if (!executable(bin)) throw std::invalid_argument(fmt::format("--bin {}: not an executable file", bin));
    return fs::absolute(bin).string();
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && executable(fs::path(d) / bin)) return (fs::path(d) / bin).string();
  throw std::invalid_argument(fmt::format("--bin {}: no such program on PATH (install it, or give its path)", bin));
}

std::string last_lines(const fs::path& file, int n) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t k = lines.size() > std::size_t(n) ? lines.size() - n : 0; k < lines.size(); ++k) out += "\n  " + lines[k];
  return out.empty() ? " (empty)" : out;
}

// LAMMPS and LIGGGHTS: the state as a data file and deck (the code's own
// dialect), the program run in the case's folder, the dump read back.
//
// Any other code through the adapter protocol (docs/validation-of-other-
// codes.md "Bringing your own code"): the neutral input (scene.data,
// case.json) written to the case's folder, the user's command run there
// with {case_dir} replaced by that folder, the same dump read back; a
// not_run.txt the command leaves says the code cannot express the case.
class LammpsFamilyCode : public Code {
 public:
  using Exporter = LammpsExport (*)(const System&, const Params&, const std::string&, long long, long long, long long);
  LammpsFamilyCode(std::string name, const std::string& bin, Exporter exporter)
      : name_(std::move(name)), bin_(resolve_program(bin)), exporter_(exporter),
        convention_(name_ == "lammps" ? contact::Damping::mass_velocity : contact::Damping::restitution) {}
  // the adapter: `run` holds {case_dir}
  LammpsFamilyCode(std::string name, std::string run, contact::Damping convention)
      : name_(std::move(name)), exporter_(nullptr), run_(std::move(run)), convention_(convention) {
    if (run_.find("{case_dir}") == std::string::npos)
      throw std::invalid_argument(fmt::format("--run '{}': the command must name the case's folder as {{case_dir}}", run_));
  }
  std::string name() const override { return name_; }
  contact::Damping damping_convention() const override { return convention_; }
  System advance(const System& s0, const Params& P, long long steps, const std::string& dir) override {
    System s = run_deck(s0, P, dir, steps, std::max(steps, 1LL), 0);  // a dump at step 0 and at the last step
    const fs::path dump = fs::path(dir) / "dump.forces";
    std::ifstream dump_in(dump);
    if (!dump_in) throw std::runtime_error(fmt::format("{}: no dump written", dump.string()));
    const auto f = read_dump_last_frame(dump_in, dump.string(), steps, s.p.size());
    std::unordered_map<std::uint64_t, std::size_t> index;  // the data file's ids (particle_id) -> particle
    for (std::size_t i = 0; i < s.p.size(); ++i) index[particle_id(s, i)] = i;
    for (std::size_t k = 0; k < s.p.size(); ++k) {
      const long long id = std::llround(f.at("id")[k]);
      const auto at = index.find(std::uint64_t(std::max(id, 0LL)));
      if (at == index.end()) throw std::runtime_error(fmt::format("dump: atom id {} is none of the state's", id));
      const std::size_t i = at->second;
      // LAMMPS wraps x and y (and a periodic z) into the box: take the image
      // nearest the start (the true one for a grain that moved less than half
      // a box; any image is the same state to the forces and the cases).
      auto near_start = [](double v, double v0, double L) { return v + L * std::round((v0 - v) / L); };
      const double z = f.at("z")[k];
      s.p.x[i] = near_start(f.at("x")[k], s0.p.x[i], s.box.Lx);
      s.p.y[i] = near_start(f.at("y")[k], s0.p.y[i], s.box.Ly);
      s.p.z[i] = s.box.periodic_z() ? near_start(z, s0.p.z[i], s.box.Lz) : z;
      s.p.vx[i] = f.at("vx")[k]; s.p.vy[i] = f.at("vy")[k]; s.p.vz[i] = f.at("vz")[k];
      s.p.wx[i] = f.at("omegax")[k]; s.p.wy[i] = f.at("omegay")[k]; s.p.wz[i] = f.at("omegaz")[k];
      s.p.fx[i] = f.at("fx")[k]; s.p.fy[i] = f.at("fy")[k]; s.p.fz[i] = f.at("fz")[k];
      s.p.tx[i] = f.at("tqx")[k]; s.p.ty[i] = f.at("tqy")[k]; s.p.tz[i] = f.at("tqz")[k];
    }
    // The top plate moves as one rigid body: its velocity is its members' (all equal, no rotation).
    if (s.top.present && s.top.end > s.top.begin) {
      double vx = 0.0, vz = 0.0;
      for (std::size_t i = s.top.begin; i < s.top.end; ++i) { vx += s.p.vx[i]; vz += s.p.vz[i]; }
      s.top.VX = vx / double(s.top.end - s.top.begin);
      s.top.VZ = vz / double(s.top.end - s.top.begin);
    }
    return s;
  }

  std::vector<PlateSample> drive(const System& s0, const Params& P, long long steps, long long every,
                                 const std::string& dir) override {
    if (!s0.top.present) throw std::invalid_argument("drive: the state has no top plate");
    run_deck(s0, P, dir, steps, 0, every);
    const fs::path file = fs::path(dir) / "plate.series";
    std::ifstream in(file);
    if (!in) throw std::runtime_error(fmt::format("{}: no plate series written", file.string()));
    std::vector<PlateSample> out;
    for (const PlateRow& r : read_plate_series(in, file.string(), steps, every))
      out.push_back({s0.t + double(r.step) * P.integrate.dt, r.X, r.VX, r.F});
    return out;
  }

 private:
  // s0 without its contact histories (a LAMMPS data file holds none) written
  // to a fresh dir as the code's input and run there; returns that state.
  // Throws naming the program, its exit and its last words.
  System run_deck(const System& s0, const Params& P, const std::string& dir, long long steps, long long dump_every,
                  long long series_every) const {
    System s = s0;
    s.history.clear();
    fs::remove_all(dir);
    if (!run_.empty()) return run_adapter(s, P, dir, steps, dump_every, series_every);
    exporter_(s, P, dir, steps, dump_every, series_every);
    const std::string cmd = fmt::format("cd '{}' && '{}' -in in.granref -log log.lammps -screen none > lmp.out 2>&1", dir, bin_);
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
      throw std::runtime_error(fmt::format("{} failed ({}) in {}; log.lammps ends:{}; its output ends:{}", bin_, how_it_ended(rc),
                                           dir, last_lines(fs::path(dir) / "log.lammps", 5),
                                           last_lines(fs::path(dir) / "lmp.out", 3)));
    }
    return s;
  }

  static std::string how_it_ended(int rc) {
    return WIFEXITED(rc) ? fmt::format("exit status {}", WEXITSTATUS(rc))
                         : fmt::format("killed by signal {}", WIFSIGNALED(rc) ? WTERMSIG(rc) : -1);
  }

  System run_adapter(const System& s, const Params& P, const std::string& dir, long long steps, long long dump_every,
                     long long series_every) const {
    export_adapter_input(s, P, dir, steps, dump_every, series_every);
    const std::string abs = fs::absolute(dir).string();
    std::string cmd = run_;
    for (std::size_t at; (at = cmd.find("{case_dir}")) != std::string::npos;) cmd.replace(at, 10, "'" + abs + "'");
    // (a newline before the closing parenthesis: a command ending in a comment stays whole)
    const int rc = std::system(fmt::format("cd '{}' && ( {}\n) > adapter.out 2>&1", abs, cmd).c_str());
    if (rc != 0)
      throw std::runtime_error(fmt::format("the adapter '{}' failed ({}) in {}; its output ends:{}", run_, how_it_ended(rc),
                                           dir, last_lines(fs::path(dir) / "adapter.out", 5)));
    std::ifstream why(fs::path(dir) / "not_run.txt");
    if (why) {
      std::string reason;
      std::getline(why, reason);
      throw LawNotExported("adapter: " + (reason.empty() ? std::string("(no reason given)") : reason));
    }
    return s;
  }

  std::string name_, bin_;
  Exporter exporter_;
  std::string run_;  // the adapter's command (empty: a built-in code)
  contact::Damping convention_;
};

// The differences of another code that granref cannot predict and
// docs/validation-of-other-codes.md documents: a failing check of one of
// them names its reason in the table (it still fails).
void annotate_known_differences(const std::string& code, std::vector<CaseResult>& results,
                                const contact::ContactModel* state_model) {
  if (code == "lammps") {
    // A user's state whose law gives each pair its own eta: LAMMPS' gran styles take one gamma_n.
    const bool own_eta = state_model && state_model->damping == contact::Damping::restitution &&
                         state_model->eta_of(Body::grain, Body::fixed) !=
                             state_model->m_eff_of(Body::grain, Body::fixed) * state_model->eta_grain_grain() /
                                 state_model->m_eff_grain_grain();
    for (auto& r : results)
      for (auto& c : r.checks)
        if (!c.pass() && own_eta && r.name.rfind("state_", 0) == 0)
          c.known_difference = "the state's law gives each pair its own eta (contact.damping = restitution); LAMMPS' "
                               "gran styles take one gamma_n for every pair";
    return;
  }
  if (code == "yade") {
    // validation/adapters/yade_findings.txt holds the set; docs/validation-of-other-codes.md "Yade".
    for (auto& r : results)
      for (auto& c : r.checks) {
        if (c.pass()) continue;
        if (r.name == "oblique_impact_sticking" || r.name == "oblique_impact_sliding_clamped")
          c.known_difference = "Yade's linear law takes the contact point at R - delta/2 from each centre (the "
                               "middle of the overlap), granref and gran/hooke/history at R";
        if (r.name.rfind("chung_ooi_", 0) == 0)
          c.known_difference = "Yade's Mindlin shear force is incremental (F_t -= k_t(delta) du, the stiffness of "
                               "the moment), and its contact point is the middle of the overlap (a lever of R - delta "
                               "on a plane, R - delta/2 between spheres)";
      }
    return;
  }
  if (code != "liggghts") return;
  const std::string arm = "LIGGGHTS applies the tangential force at R - delta/2 from the centre, granref and "
                          "gran/hooke/history at R";
  for (auto& r : results)
    for (auto& c : r.checks) {
      if (c.pass()) continue;
      const bool impact = (r.name == "oblique_impact_sliding" || r.name == "oblique_impact_sliding_clamped" ||
                           r.name == "oblique_impact_sticking") &&
                          c.quantity.find("vs velocity Verlet") != std::string::npos;
      if (impact) c.known_difference = arm;
      // (on the plane too: fix wall/gran, like granref, at R)
      if (r.name.rfind("chung_ooi_", 0) == 0) c.known_difference = arm;
      // validation/crosscode/liggghts_packing_model.py reproduces LIGGGHTS'
      // packing forces to 4e-14 with this rule (tangential_model_history.h).
      if (r.name == "packing_forces" || r.name == "packing_trajectory")
        c.known_difference = "LIGGGHTS bounds only the tangential spring by mu |f_n| and adds the dashpot unbounded "
                             "(granref and gran/hooke/history bound spring and dashpot together, and zero a new "
                             "contact's dashpot above the limit); and " + arm;
    }
}

}  // namespace

std::vector<PlateSample> Code::drive(const System&, const Params&, long long, long long, const std::string&) {
  throw std::runtime_error("this code runs no driven state (Code::drive)");
}

namespace {
// s0 advanced by `steps` velocity-Verlet steps on engine_kind; sample(s)
// after every `every` steps (0: never).
System run_on_engine(const std::string& engine_kind, const System& s0, const Params& P, long long steps,
                     long long every = 0, const std::function<void(const System&)>& sample = {}) {
  System s = s0;
  auto engine = make_engine(engine_kind, engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  evaluate_forces(s, *engine);
  Cadence cadence(cfg.dt);
  cadence.every(every, [&](long long) { sample(s); });
  long long k = 0;
  cadence.run(k, steps, [&] { velocity_verlet_step(s, *engine, cfg); });
  return s;
}
}  // namespace

std::vector<PlateSample> drive_on_engine(const std::string& engine_kind, const System& s0, const Params& P,
                                         long long steps, long long every) {
  if (!s0.top.present) throw std::invalid_argument("drive: the state has no top plate");
  std::vector<PlateSample> out;
  run_on_engine(engine_kind, s0, P, steps, every,
                [&](const System& s) { out.push_back({s.t, s.top.X, s.top.VX, s.k_m * (s.X_end - s.top.X)}); });
  return out;
}

System advance_on_engine(const std::string& engine_kind, const System& s0, const Params& P, long long steps) {
  return run_on_engine(engine_kind, s0, P, steps);
}

System advance_on_engine(const std::string& engine_kind, const System& s0, const Params& P, long long steps,
                         long long every, const std::function<void(const System&)>& sample) {
  return run_on_engine(engine_kind, s0, P, steps, every, sample);
}

std::unique_ptr<Code> make_code(const std::string& name, const std::string& bin, contact::Damping convention) {
  if (name == "granref") return std::make_unique<GranrefCode>();
  if (name == "cmd" || name == "yade") return std::make_unique<LammpsFamilyCode>(name, bin, convention);
  if (name == "lammps") return std::make_unique<LammpsFamilyCode>("lammps", bin.empty() ? "lmp" : bin, &export_lammps);
  if (name == "liggghts")
    return std::make_unique<LammpsFamilyCode>("liggghts", bin.empty() ? "liggghts" : bin, &export_liggghts);
  throw std::invalid_argument(fmt::format("--code {}: accepted granref, lammps, liggghts, yade, cmd", name));
}

std::string yade_command(const std::string& script, const std::string& yade_bin) {
  const std::string program = yade_bin.empty() ? "" : resolve_program(yade_bin);
  for (const auto* p : {&script, &program})
    if (p->find('\'') != std::string::npos)
      throw std::invalid_argument(fmt::format("{}: a path with a single quote cannot be quoted for the shell", *p));
  return fmt::format("{}/usr/bin/python3 '{}' {{case_dir}}", program.empty() ? "" : "YADE='" + program + "' ", script);
}

Report run_validation(const std::string& code_name, const std::string& bin, const std::vector<std::string>& only,
                      const std::string& out_dir, const std::function<void(const std::string&)>& progress,
                      const std::string& state, contact::Damping convention) {
  std::vector<CaseInfo> available = cases();
  if (!state.empty()) available.insert(available.end(), state_cases().begin(), state_cases().end());
  auto is_state_case = [](const std::string& n) {
    for (const auto& c : state_cases())
      if (c.name == n) return true;
    return false;
  };
  std::vector<std::string> names = only;
  if (names.empty())
    for (const auto& c : available) names.push_back(c.name);
  for (const auto& n : names) {
    bool known = false;
    for (const auto& c : available) known |= c.name == n;
    if (!known) {
      std::string all;
      for (const auto& c : available) all += (all.empty() ? "" : ", ") + c.name;
      throw std::invalid_argument(fmt::format("--only {}: no such case (cases: {}{})", n, all,
                                              is_state_case(n) ? "; give --state CKPT for it" : ""));
    }
  }
  Checkpoint user;
  if (!state.empty()) {
    try {
      user = load_checkpoint(state);
    } catch (const std::exception& e) {
      throw std::invalid_argument(fmt::format("--state: {}", e.what()));
    }
  }
  auto code = make_code(code_name, bin, convention);
  // The folder first: one that cannot be made or written stops here, before the cases run.
  try {
    fs::create_directories(out_dir);
    write_file_atomic((fs::path(out_dir) / ".writable").string(), "");
    fs::remove(fs::path(out_dir) / ".writable");
  } catch (const std::exception& e) {
    throw IoError(fmt::format("validate: the output folder {} cannot be written ({}); no case was run", out_dir, e.what()));
  }
  Report rep;
  const std::string work = (fs::path(out_dir) / "work").string();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (progress) progress(fmt::format("validate {}: [{}/{}] {}", code->name(), k + 1, names.size(), names[k]));
    rep.results.push_back(is_state_case(names[k]) ? run_state_case(names[k], user.system, user.params, *code, work)
                                                  : run_case(names[k], *code, work));
  }
  annotate_known_differences(code->name(), rep.results, state.empty() ? nullptr : &user.system.contact);
  rep.json_path = (fs::path(out_dir) / "validate.json").string();
  // replace: a foreign program's log quoted in an error may hold bytes that are not UTF-8
  write_file_atomic(rep.json_path,
                    to_json(rep.results, code->name()).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  rep.pass = std::none_of(rep.results.begin(), rep.results.end(), [](const CaseResult& r) { return r.fails(); });
  for (const auto& r : rep.results) rep.checks += r.not_run.empty() ? int(r.checks.size()) + (r.error.empty() ? 0 : 1) : 0;
  return rep;
}

namespace {
std::string xml_escaped(const std::string& in) {
  std::string out;
  for (const unsigned char ch : in) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (ch < 0x20 && ch != '\n' && ch != '\t') out += fmt::format("&#{};", int(ch));  // XML 1.0 takes no other controls
        else out += char(ch);
    }
  }
  return out;
}
}  // namespace

std::string to_junit(const std::vector<CaseResult>& results, const std::string& code) {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  std::string cases;
  for (const auto& r : results) {
    const std::string cls = xml_escaped(r.name);
    if (!r.not_run.empty()) {
      ++tests, ++skipped;
      cases += fmt::format("    <testcase classname=\"{}\" name=\"(not run)\"><skipped message=\"{}\"/></testcase>\n", cls,
                           xml_escaped(r.not_run));
      continue;
    }
    if (!r.error.empty()) {
      ++tests, ++errors;
      cases += fmt::format("    <testcase classname=\"{}\" name=\"(did not run)\"><error message=\"{}\"/></testcase>\n",
                           cls, xml_escaped(r.error));
    }
    for (const auto& c : r.checks) {
      ++tests;
      cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\">", cls, xml_escaped(c.quantity));
      if (!c.pass()) {
        ++failures;
        const std::string what = fmt::format("expected {:.17g}, measured {:.17g}, deviation {:.6g}, tolerance {:.6g}",
                                             c.expected, c.measured, c.deviation(), c.tolerance);
        cases += fmt::format("<failure message=\"{}\">{}&#10;basis: {}{}</failure>", xml_escaped(what), xml_escaped(what),
                             xml_escaped(c.basis),
                             c.known_difference.empty() ? "" : "&#10;documented: " + xml_escaped(c.known_difference));
      }
      cases += "</testcase>\n";
    }
  }
  return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\"granref validate "
                     "--code {}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\">\n{}  </testsuite>\n</testsuites>\n",
                     xml_escaped(code), tests, failures, errors, skipped, cases);
}

std::string table(const std::vector<CaseResult>& results) {
  // Column widths from the longest case name and quantity: aligned whatever they are.
  std::size_t wc = 4, wq = 8;
  for (const auto& r : results) {
    wc = std::max(wc, r.name.size());
    for (const auto& c : r.checks) wq = std::max(wq, c.quantity.size());
  }
  std::string t = fmt::format("{:<{}} {:<{}} {:>13} {:>13} {:>10} {:>9}  {}\n", "case", wc, "quantity", wq, "expected",
                              "measured", "deviation", "tolerance", "");
  int failed = 0, total = 0;
  std::vector<std::string> failed_cases, not_run;
  for (const auto& r : results) {
    if (!r.not_run.empty()) {
      t += fmt::format("{:<{}} {:<{}} {}\n", r.name, wc, "(not run)", wq, "NOT RUN: " + r.not_run);
      not_run.push_back(r.name);
      continue;
    }
    if (!r.pass()) failed_cases.push_back(r.name);
    if (!r.error.empty()) {
      t += fmt::format("{:<{}} {:<{}} {}\n", r.name, wc, "(did not run)", wq, "FAIL: " + r.error);
      ++failed, ++total;
      continue;
    }
    for (const auto& c : r.checks) {
      const std::string verdict =
          c.pass() ? "pass" : c.known_difference.empty() ? "FAIL" : "FAIL (documented: " + c.known_difference + ")";
      t += fmt::format("{:<{}} {:<{}} {:>13.9g} {:>13.9g} {:>10.2e} {:>9.2e}  {}\n", r.name, wc, c.quantity, wq,
                       c.expected, c.measured, c.deviation(), c.tolerance, verdict);
      failed += !c.pass();
      ++total;
    }
  }
  auto listed = [](const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  t += fmt::format("{} of {} checks pass{}{}; tolerances and their derivations: the JSON (basis) and "
                   "docs/validation-of-other-codes.md\n", total - failed, total,
                   failed_cases.empty() ? "" : "; failed cases: " + listed(failed_cases),
                   not_run.empty() ? "" : "; not run (law not exported to this code): " + listed(not_run));
  return t;
}

nlohmann::json to_json(const std::vector<CaseResult>& results, const std::string& code) {
  nlohmann::json j = {{"code", code}, {"pass", true}, {"cases", nlohmann::json::array()}};
  for (const auto& r : results) {
    nlohmann::json c = {{"name", r.name}, {"pass", r.pass()}, {"checks", nlohmann::json::array()}};
    if (!r.error.empty()) c["error"] = r.error;
    if (!r.not_run.empty()) c["not_run"] = r.not_run;
    for (const auto& k : r.checks)
      c["checks"].push_back({{"quantity", k.quantity}, {"expected", k.expected}, {"measured", k.measured},
                             {"deviation", k.deviation()}, {"tolerance", k.tolerance}, {"basis", k.basis},
                             {"pass", k.pass()}, {"known_difference", k.known_difference}});
    if (r.fails()) j["pass"] = false;
    j["cases"].push_back(c);
  }
  return j;
}

}  // namespace granref::validation
