#pragma once
// `granref validate`: scenes with known answers, run by the DEM code under test,
// scored against the answer with a tolerance whose derivation is printed beside
// it (docs/validation-of-other-codes.md). A code is anything that can advance a
// granref state by velocity-Verlet steps: granref's own engines in process, or
// an external program (LAMMPS) fed the state as its input and read back from
// its output. A case that cannot be run (the program is missing, crashes,
// writes nothing or garbage) is a failure naming the case, never a pass; a
// case whose contact law granref cannot write in the code's deck is reported
// as not run, with the reason.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref::validation {

// One line of the table: a measured quantity against its expected value.
struct Check {
  std::string quantity;
  double expected = 0.0, measured = 0.0, tolerance = 0.0;
  std::string basis;  // how the expected value and the tolerance were derived
  // When this check fails on a code for a reason documented in
  // docs/validation-of-other-codes.md (a difference granref cannot predict),
  // that reason: the table prints it beside FAIL.
  std::string known_difference;
  Check() = default;
  Check(std::string q, double exp, double meas, double tol, std::string why, std::string known = "")
      : quantity(std::move(q)), expected(exp), measured(meas), tolerance(tol), basis(std::move(why)),
        known_difference(std::move(known)) {}
  double deviation() const { return measured - expected; }
  bool pass() const;  // |deviation| <= tolerance, both finite
};

struct CaseResult {
  std::string name;
  std::vector<Check> checks;
  std::string error;  // non-empty: the case did not run (a failure)
  // Non-empty: the case needs a contact law granref does not export to this
  // code (io/lammps_export.hpp LawNotExported; why). Neither a pass nor a
  // failure of the code: the table says NOT RUN and the reason, and the
  // verdict of the other cases stands.
  std::string not_run;
  bool pass() const;
  bool fails() const;  // neither passed nor not run: what makes a report fail
};

struct CaseInfo {
  std::string name, what;  // what: the scene and where its answer comes from
};
const std::vector<CaseInfo>& cases();

// One sample of a driven state's top plate: time, centre-of-mass position
// and velocity along x, and the drive spring's force k_m (X_end - X).
struct PlateSample {
  double t, X, VX, F;
};

// The code under test. advance() returns the state after `steps` steps of
// P.integrate.dt from s (positions, velocities, spins, and the forces and
// torques of the last step); work_dir is a folder the code may write to.
class Code {
 public:
  virtual ~Code() = default;
  virtual std::string name() const = 0;
  // The normal damping the code runs with (core/contact_model.hpp): granref's
  // and LIGGGHTS' decks give each pair its own eta (restitution), LAMMPS'
  // gran styles one gamma_n for all (mass_velocity). Cases whose expected
  // value depends on it (a grain on a fixed sphere) build their state in the
  // code's convention and predict its answer there.
  virtual contact::Damping damping_convention() const { return contact::Damping::restitution; }
  virtual System advance(const System& s, const Params& P, long long steps, const std::string& work_dir) = 0;
  // The top plate's path over `steps` steps from s (a state with a top plate,
  // its spring end moving at s.V_d), sampled after every `every` steps. A
  // code that cannot throws (the case then fails, naming why).
  virtual std::vector<PlateSample> drive(const System& s, const Params& P, long long steps, long long every,
                                         const std::string& work_dir);
};
// s advanced by `steps` velocity-Verlet steps of P.integrate.dt on one of
// granref's engines ("reference" or "cell_list"): the expected trajectory of
// the cases, and the granref code.
System advance_on_engine(const std::string& engine_kind, const System& s, const Params& P, long long steps);
// The same, sample(s) called after every `every` steps (the state then: its
// forces and the summary of their evaluation, System::last).
System advance_on_engine(const std::string& engine_kind, const System& s, const Params& P, long long steps,
                         long long every, const std::function<void(const System&)>& sample);
// The same, returning the top plate's path sampled every `every` steps.
std::vector<PlateSample> drive_on_engine(const std::string& engine_kind, const System& s, const Params& P,
                                         long long steps, long long every);

// "granref" (the cell-list engine; bin ignored), "lammps" (bin: the program,
// default "lmp" on PATH) or "liggghts" (default "liggghts"). Throws
// std::invalid_argument otherwise, or when bin is no executable.
// "cmd": any code through the adapter protocol, bin its command (holding
// {case_dir}), scored in the given damping convention; "yade": the same,
// bin the command yade_command() makes, the report's code named yade.
std::unique_ptr<Code> make_code(const std::string& name, const std::string& bin = "",
                                contact::Damping convention = contact::Damping::restitution);

// The adapter command of `validate --code yade`: Debian's python3 on the
// adapter script (validation/adapters/yade.py, found by the caller), with
// $YADE the program yade_bin (a path, or a name on PATH) when it is given,
// else yade on PATH as the script finds it. Throws std::invalid_argument
// when yade_bin is no executable or a path holds a single quote.
std::string yade_command(const std::string& script, const std::string& yade_bin);

// Runs one case on code; never throws for a failure of the code (it becomes
// the result's error). Throws std::invalid_argument for an unknown case name.
CaseResult run_case(const std::string& name, Code& code, const std::string& work_dir);

// The cases on a state the user brings (a checkpoint: granref's own, or
// `granref import-lammps`), run with its own parameters, every contact new
// (another code's input carries no contact histories):
// state_forces (its forces and torques) and state_trajectory (40 steps),
// against granref's reference engine.
const std::vector<CaseInfo>& state_cases();
CaseResult run_state_case(const std::string& name, const System& s, const Params& P, Code& code,
                          const std::string& work_dir);

// The whole command: the cases named in only (empty: all) on code, a progress
// line per case, work files under out_dir/<case>/, out_dir/validate.json
// written atomically. state: a checkpoint whose state_cases() run too (and
// may be named in only); empty: none. Throws std::invalid_argument for an
// unknown code, case, a --bin that is no program or a state that does not
// load (before any case runs).
// The folder is made and written to before any case runs: one that cannot be
// written stops the command there (IoError, naming it), not after the cases.
struct Report {
  std::vector<CaseResult> results;
  std::string json_path;
  bool pass = false;
  int checks = 0;  // checks made by the cases that ran: 0 is no pass, whatever pass says (exit 6)
};
Report run_validation(const std::string& code, const std::string& bin, const std::vector<std::string>& only,
                      const std::string& out_dir, const std::function<void(const std::string&)>& progress = {},
                      const std::string& state = "", contact::Damping convention = contact::Damping::restitution);

std::string table(const std::vector<CaseResult>& results);
nlohmann::json to_json(const std::vector<CaseResult>& results, const std::string& code);
// JUnit XML for CI dashboards: one testsuite (the code), one testcase per
// check (classname the case, name the quantity), a failure with expected,
// measured, deviation, tolerance and basis; a case that did not run is one
// testcase with an error, one not run (its law not exported) one skipped.
std::string to_junit(const std::vector<CaseResult>& results, const std::string& code);

}  // namespace granref::validation
