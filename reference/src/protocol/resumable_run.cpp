#include "granref/protocol/resumable_run.hpp"

#include <utility>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"

namespace granref {
namespace {
std::string table_path(const std::string& stem, const TableSpec& t) { return stem + "." + t.name + ".tsv"; }
}  // namespace

ResumableRun::ResumableRun(CheckpointKind kind, std::string stem, std::vector<TableSpec> tables, bool snapshots)
    : kind_(kind), stem_(std::move(stem)) {
  for (const TableSpec& t : tables) {
    tables_.push_back(std::make_unique<TsvWriter>(table_path(stem_, t), t.comments, t.columns));
    names_.push_back(t.name);
  }
  if (snapshots) {
    dump_ = std::make_unique<LammpsDumpWriter>(stem_ + ".dump");
    vtu_ = std::make_unique<VtuSeriesWriter>(stem_);
  }
}

ResumableRun::ResumableRun(CheckpointKind kind, std::string stem, std::vector<TableSpec> tables, bool snapshots,
                           const nlohmann::json& outputs, double wall_before)
    : kind_(kind), stem_(std::move(stem)), wall_before_(wall_before) {
  for (const TableSpec& t : tables) {
    tables_.push_back(
        std::make_unique<TsvWriter>(table_path(stem_, t), t.columns.size(), outputs.at(t.name).get<std::uint64_t>()));
    names_.push_back(t.name);
  }
  if (snapshots) {
    dump_ = std::make_unique<LammpsDumpWriter>(stem_ + ".dump", outputs.at("dump").get<std::uint64_t>());
    vtu_ = std::make_unique<VtuSeriesWriter>(
        stem_, outputs.at("vtu_frames").get<std::vector<std::pair<double, std::string>>>());
  }
}

nlohmann::json ResumableRun::outputs() {
  nlohmann::json o = nlohmann::json::object();
  for (std::size_t i = 0; i < tables_.size(); ++i) o[names_[i]] = tables_[i]->bytes();
  o["dump"] = dump_ ? dump_->bytes() : 0;
  o["vtu_frames"] = vtu_ ? vtu_->frames() : std::vector<std::pair<double, std::string>>{};
  return o;
}

double ResumableRun::wall_seconds() const {
  return wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

void ResumableRun::checkpoint(const std::string& path, System& s, const Params& P, Integrator& integ, Engine& engine,
                              nlohmann::json fields) {
  fields["outputs"] = outputs();
  const nlohmann::json proto = protocol_record(kind_, std::move(fields));
  integ.synchronize(s, engine);
  write_checkpoint(path, s, P, proto);
}

std::string ResumableRun::run_loop(const Cadence& cadence, long long& k, long long k_end,
                                   const std::function<void()>& step, const std::function<bool()>& stop) {
  try {
    cadence.run(k, k_end, step, stop);
  } catch (const InstabilityError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> ResumableRun::commit() {
  std::vector<std::string> files;
  for (auto& t : tables_) {
    t->commit();
    files.push_back(t->path());
  }
  if (dump_) {
    dump_->commit();
    if (!vtu_->frames().empty()) files.push_back(vtu_->pvd_path());
    files.push_back(stem_ + ".dump");
  }
  return files;
}

}  // namespace granref
