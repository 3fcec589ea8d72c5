#pragma once
// What a resumable run carries across a checkpoint besides its System and the
// loop state of its own protocol: its output files and their byte offsets,
// the kind of checkpoint it writes, its wall clock, and how its loop ends.
// The driven run (protocol/drive.hpp) and the replica (protocol/replica.hpp)
// are each one; a campaign's workers run replicas, so they use it too.
//
// A run's outputs are tables (<stem>.<name>.tsv) and, with snapshots, the
// LAMMPS dump <stem>.dump with the VTU series <stem>.NNNNNN.vtu + .pvd. They
// stay .partial until commit(): a checkpoint records how many bytes each
// holds, and a run resumed from it reopens them cut to those bytes, so the
// resumed run appends what the uninterrupted one would have (io/output.hpp
// AtomicFile). The offsets record is {"<name>": bytes, ..., "dump": bytes,
// "vtu_frames": [[time, file], ...]}.
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/engine/engine.hpp"
#include "granref/integrate/integrator.hpp"
#include "granref/io/output.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/protocol/state.hpp"

namespace granref {

// One table of a run: the file <stem>.<name>.tsv; name is also its key in
// the offsets record.
struct TableSpec {
  std::string name;
  std::vector<std::string> comments;  // header lines of a fresh file
  std::vector<std::string> columns;
};

class ResumableRun {
 public:
  // Fresh outputs, the wall clock at zero.
  ResumableRun(CheckpointKind kind, std::string stem, std::vector<TableSpec> tables, bool snapshots);
  // Resumed: the outputs reopened at the offsets record `outputs` of a
  // checkpoint this kind of run wrote, the clock going on from wall_before.
  ResumableRun(CheckpointKind kind, std::string stem, std::vector<TableSpec> tables, bool snapshots,
               const nlohmann::json& outputs, double wall_before = 0.0);

  TsvWriter& table(std::size_t i) { return *tables_.at(i); }
  LammpsDumpWriter* dump() { return dump_.get(); }  // nullptr without snapshots
  VtuSeriesWriter* vtu() { return vtu_.get(); }

  nlohmann::json outputs();  // the offsets record (flushes the files)
  double wall_seconds() const;  // wall_before + since construction

  // A checkpoint at path: the state after the integrator's pending work
  // (Integrator::synchronize), its parameters, and the protocol record
  // {"kind": kind, "outputs": outputs(), fields...}.
  void checkpoint(const std::string& path, System& s, const Params& P, Integrator& integ, Engine& engine,
                  nlohmann::json fields);

  // cadence.run(k, k_end, step, stop), the instability guard's exception
  // caught: its message, or "" when the loop ended by k_end or stop(). After
  // an instability the last checkpoint written stays the last good state.
  static std::string run_loop(const Cadence& cadence, long long& k, long long k_end,
                              const std::function<void()>& step, const std::function<bool()>& stop);

  // Makes the tables and the dump whole; returns their paths (tables in
  // order, then with snapshots the .pvd, when it lists a frame, and the dump).
  std::vector<std::string> commit();

 private:
  CheckpointKind kind_;
  std::string stem_;
  std::vector<std::unique_ptr<TsvWriter>> tables_;
  std::vector<std::string> names_;
  std::unique_ptr<LammpsDumpWriter> dump_;
  std::unique_ptr<VtuSeriesWriter> vtu_;
  double wall_before_ = 0.0;
  std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
};

}  // namespace granref
