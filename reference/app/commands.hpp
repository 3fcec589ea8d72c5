#pragma once
// The granref program's commands: each takes its flags, calls the library and
// reports; each returns its exit code or throws (exit_policy.hpp decides the
// code of what it throws). main.cpp only declares the flags and dispatches.
#include <string>
#include <vector>

#include "granref/analysis/campaign_analysis.hpp"
#include "granref/io/case_file.hpp"
#include "granref/protocol/campaign.hpp"
#include "granref/protocol/toy.hpp"
#include "granref/validate/lammps_state.hpp"

namespace granref::app {

int cmd_run(const std::string& case_path, const Overrides& o);
int cmd_resume(const std::string& checkpoint, const std::string& out_dir);
int cmd_replica(const std::string& checkpoint, const std::string& case_path, const Overrides& o);
int cmd_campaign(const std::string& case_path, const Overrides& o, const CampaignMode& mode);
// This program's absolute path (/proc/self/exe), or argv0 where that cannot be read:
// the command a campaign plan's tasks name.
std::string program_path(const char* argv0);
int cmd_analyze(const std::string& dir, const analysis::AnalyzeOptions& opt, bool plots);
int cmd_toy(const ToySpec& spec, const std::string& out_dir, int seeds);
int cmd_export_lammps(const std::string& case_path, const std::string& from, const std::string& dir, long long steps,
                      long long dump_every, double agitate);
int cmd_forces(const std::string& checkpoint, const std::string& out, long long steps, long long every);
int cmd_bench(const std::vector<std::string>& checkpoints, const std::string& engine, long long steps, int threads,
              double skin, int rounds);
int cmd_tile(const std::string& from, const std::string& out, int nx, int ny);
struct ImportFlags {
  std::string data, case_path, deck, out = "imported.ckpt";
  bool defaults = false;
  ImportRoles roles;
};
int cmd_import_lammps(const ImportFlags& f);
// granref replay-deck IN DATA -o DIR: the user's deck made a replay of DATA (io/lammps_deck.hpp).
int cmd_replay_deck(const std::string& deck, const std::string& data, const std::string& out, long long steps,
                    long long dump_every);
// validate --code yade's adapter command: validation/adapters/yade.py as the
// program finds it (io/resources.hpp), yade_bin the yade program if given.
std::string yade_adapter(const std::string& yade_bin);
int cmd_validate(const std::string& code, const std::string& bin, const std::vector<std::string>& only,
                 const std::string& out, bool list, const std::string& state, const std::string& junit,
                 contact::Damping convention);
int cmd_defaults();

}  // namespace granref::app
