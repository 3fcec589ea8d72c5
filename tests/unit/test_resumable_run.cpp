// ResumableRun (protocol/resumable_run.hpp): a run cut at a checkpoint's
// offsets and resumed appends what the uninterrupted run writes, byte for
// byte; its outputs stay .partial until commit; its loop end reports the
// instability guard's message and leaves the step count at the step that threw.
#include <catch2/catch.hpp>

#include <filesystem>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/protocol/resumable_run.hpp"
#include "support/files.hpp"

using namespace granref;
namespace fs = std::filesystem;

namespace {
std::vector<TableSpec> two_tables() {
  return {{"a", {"table a"}, {"t", "x"}}, {"b", {"table b"}, {"t", "y", "z"}}};
}
void rows(ResumableRun& run, int from, int to) {
  for (int k = from; k < to; ++k) {
    run.table(0).row({double(k), 0.1 * k});
    if (k % 3 == 0) run.table(1).row({double(k), 1.0 / (k + 1), -double(k)});
  }
}
}  // namespace

TEST_CASE("a resumed run appends to its outputs what the uninterrupted one writes", "[protocol]") {
  const fs::path dir = test::scratch_dir("resumable-run");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string whole = (dir / "whole").string(), cut = (dir / "cut").string();

  ResumableRun uninterrupted(CheckpointKind::driven, whole, two_tables(), false);
  rows(uninterrupted, 0, 20);
  CHECK(uninterrupted.commit() == std::vector<std::string>{whole + ".a.tsv", whole + ".b.tsv"});

  nlohmann::json offsets;
  {
    ResumableRun first(CheckpointKind::driven, cut, two_tables(), false);
    rows(first, 0, 7);
    offsets = first.outputs();  // the checkpoint after row 6
    rows(first, 7, 11);         // written after it, then lost: the process dies
    CHECK(offsets.at("a").get<std::uint64_t>() > 0);
    CHECK(offsets.at("dump").get<std::uint64_t>() == 0);  // no snapshots
    CHECK(offsets.at("vtu_frames").empty());
  }
  CHECK_FALSE(fs::exists(cut + ".a.tsv"));  // never committed: only the .partial files
  ResumableRun resumed(CheckpointKind::driven, cut, two_tables(), false, offsets, 12.5);
  CHECK(resumed.wall_seconds() >= 12.5);  // the clock goes on from the checkpoint's
  rows(resumed, 7, 20);
  resumed.commit();
  CHECK(test::slurp(cut + ".a.tsv") == test::slurp(whole + ".a.tsv"));
  CHECK(test::slurp(cut + ".b.tsv") == test::slurp(whole + ".b.tsv"));
  fs::remove_all(dir);
}

TEST_CASE("a run's loop end: the instability guard's message, or none", "[protocol]") {
  Cadence cadence(0.1);
  int done = 0;
  long long k = 0;
  CHECK(ResumableRun::run_loop(cadence, k, 10, [&] { ++done; }, {}) == "");
  CHECK(k == 10);
  k = 0;
  const std::string msg = ResumableRun::run_loop(
      cadence, k, 10, [&] { if (k == 4) throw InstabilityError("overlap beyond the bound", k, 0.4); }, {});
  CHECK(msg.find("overlap beyond the bound") != std::string::npos);
  CHECK(k == 4);  // the step that threw is counted
  k = 0;
  CHECK(ResumableRun::run_loop(cadence, k, 10, [] {}, [&] { return k >= 3; }) == "");
  CHECK(k == 3);  // a stop request before step 4
}
