// Checkpoints: resuming reproduces the uninterrupted run bit for bit (both
// engines, and the driven run's outputs byte for byte); a truncated,
// corrupted, foreign or wrong-version file is refused whole.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <rapidcheck/catch.h>

#include <boost/crc.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "granref/protocol/state.hpp"
#include "granref/protocol/stop.hpp"
#include "granref/core/random.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/engine/walls.hpp"
#include "granref/protocol/prepare.hpp"
#include "support/engines.hpp"
#include "support/polydisperse.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;
namespace fs = std::filesystem;
using test::slurp;

namespace {
void run_steps(System& s, Engine& e, const Params& P, long long n) {
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  for (long long k = 0; k < n; ++k) velocity_verlet_step(s, e, cfg);
}
// Rewrites the trailing CRC so that a deliberate edit is judged on its content.
// The reader's refusal of bytes, or "accepted".
std::string refused(const std::string& bytes) {
  try {
    load_checkpoint_bytes(bytes, "damaged");
  } catch (const CheckpointError& e) {
    return std::string(e.what());
  }
  return std::string("accepted");
}

void reseal(std::string& b) {
  boost::crc_32_type crc;
  crc.process_bytes(b.data(), b.size() - 4);
  const std::uint32_t c = crc.checksum();
  std::memcpy(&b[b.size() - 4], &c, 4);
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("resuming from a checkpoint reproduces the uninterrupted run bitwise", "[checkpoint]",
                        test::EngineTypes) {
  Params P = test::small_cell(120);
  // with friction the histories and spins are state too; with rolling the rolling histories; hertz
  // changes the law only
  const std::string model = GENERATE("frictionless", "friction", "hertz", "rolling");
  INFO(model);
  P.contact.mu = model == "frictionless" ? 0.0 : 0.5;
  if (model == "hertz") P.contact.normal = "hertz";
  if (model == "rolling") {
    P.contact.rolling = "sds";
    P.contact.mu_r = 0.1;
    P.contact.gamma_r = 1.0;
  }
  System start = test::prepared<TestType>(P);
  // Stirred (rms grain speed 0.3): grains cross cells and the neighbour list is
  // rebuilt often, so the list the resumed engine builds at step n differs
  // from the one the uninterrupted engine holds there. Without a canonical
  // pair order this test fails on the cell-list engine.
  test::stir(start, P.scene.seed, 78, 0.3, P.contact.mu > 0 ? 0.6 : 0.0);
  const long long n = 1500;

  System straight = start;
  TestType e1(engine_config_for(P));
  run_steps(straight, e1, P, 2 * n);

  System first = start;
  TestType e2(engine_config_for(P));
  run_steps(first, e2, P, n);
  Checkpoint c = load_checkpoint_bytes(checkpoint_bytes(first, P, {{"kind", "test"}}), "memory");
  CHECK(first_difference(first, c.system).empty());  // the file holds the whole state
  if (P.contact.mu > 0) CHECK(c.system.history.size() > 50);  // ... histories included
  if (model == "rolling") CHECK(c.system.history.roll.size() == 3 * c.system.history.size());
  if (model == "rolling") CHECK(c.system.contact.rolling_on());  // ... and the sub-models
  if (model == "hertz") CHECK(c.system.contact.normal == contact::Normal::hertz);
  TestType e3(engine_config_for(c.params));           // a fresh engine: its list is built at step n
  run_steps(c.system, e3, c.params, n);

  const std::string diff = first_difference(straight, c.system);
  INFO(diff);
  CHECK(diff.empty());
  CHECK(c.system.step == 2 * n);
  CHECK(c.protocol["kind"] == "test");
}

TEST_CASE("a killed driven run resumed from its rolling checkpoint writes the uninterrupted outputs byte for byte",
          "[checkpoint][drive]") {
  Params P = test::small_cell(80);
  P.contact.mu = GENERATE(0.0, 0.5);
  P.run.t_max = 30.0;
  P.run.stop_after_slips = 0;
  P.run.checkpoint_every = 8.0;
  P.run.dump_every = 5.0;
  const fs::path root = test::scratch_dir(fmt::format("resume-mu{}", P.contact.mu));
  fs::remove_all(root);
  P.output.dir = (root / "straight").string();
  const DriveReport a = run_driven(P);
  REQUIRE(a.error.empty());

  P.output.dir = (root / "killed").string();
  struct Killed {};
  CHECK_THROWS_AS(run_driven(P, [](const char* phase, double t, double) {
                    if (std::string(phase) == "drive" && t >= 21.0) throw Killed{};
                  }),
                  Killed);
  CHECK(!fs::exists(P.output.dir + "/run.series.tsv"));  // only .partial files: nothing committed
  CHECK(fs::exists(P.output.dir + "/run.series.tsv.partial"));
  const Checkpoint latest = read_checkpoint(P.output.dir + "/run.latest.ckpt");
  CHECK(latest.system.t == Approx(16.0));  // the last rolling checkpoint before the kill

  const DriveReport b = resume_driven(P.output.dir + "/run.latest.ckpt");
  REQUIRE(b.error.empty());
  for (const char* f : {"run.series.tsv", "run.slips.tsv", "run.dump", "run.pvd", "run.000006.vtu"}) {
    INFO(f);
    CHECK(slurp((root / "straight" / f).string()) == slurp((root / "killed" / f).string()));
  }
  CHECK(first_difference(a.final_state, b.final_state).empty());
}

TEST_CASE("a driven run stopped by a signal is resumable and resumes to the uninterrupted outputs byte for byte",
          "[checkpoint][drive]") {
  Params P = test::small_cell(80);
  P.contact.mu = 0.5;
  P.run.t_max = 20.0;
  P.run.stop_after_slips = 0;
  P.run.checkpoint_every = 8.0;
  const fs::path root = test::scratch_dir("signal-stop");
  fs::remove_all(root);
  P.output.dir = (root / "straight").string();
  const DriveReport a = run_driven(P);
  REQUIRE(a.stop_reason == "t_max");
  P.output.dir = (root / "stopped").string();
  // the stop request arrives at t = 11.3, between two rolling checkpoints
  const DriveReport b = run_driven(P, [](const char* phase, double t, double) {
    if (std::string(phase) == "drive" && t >= 11.3) request_stop();
  });
  stop_flag().store(false);
  REQUIRE(b.stop_reason == "signal");
  CHECK(!fs::exists(P.output.dir + "/run.series.tsv"));  // left .partial: resumable
  const Checkpoint at = read_checkpoint(P.output.dir + "/run.latest.ckpt");
  CHECK(at.system.t == Approx(b.t_end));  // written where it stopped, not at the last multiple of 8
  CHECK(at.system.t > 11.0);
  const DriveReport c = resume_driven(P.output.dir + "/run.latest.ckpt");
  REQUIRE(c.stop_reason == "t_max");
  for (const char* f : {"run.series.tsv", "run.slips.tsv"}) {
    INFO(f);
    CHECK(slurp((root / "straight" / f).string()) == slurp((root / "stopped" / f).string()));
  }
  CHECK(first_difference(a.final_state, c.final_state).empty());
}

TEST_CASE("damaged checkpoints are refused with a reason", "[checkpoint]") {
  const Params P = test::small_cell(20);
  const System s = build_stick_slip(P);
  const std::string good = checkpoint_bytes(s, P, {{"kind", "test"}});
  REQUIRE_NOTHROW(load_checkpoint_bytes(good, "good"));
  SECTION("truncated") {
    CHECK_THAT(refused(good.substr(0, good.size() - 1)), Catch::Contains("truncated"));
    CHECK_THAT(refused(good.substr(0, good.size() / 2)), Catch::Contains("truncated"));
    CHECK_THAT(refused(""), Catch::Contains("truncated or empty"));
  }
  SECTION("wrong version") {
    std::string b = good;
    const std::uint32_t v = kCheckpointVersion + 1;
    std::memcpy(&b[16], &v, 4);
    CHECK_THAT(refused(b), Catch::Contains(fmt::format("format version {} (this granref reads versions 1 to {})", v,
                                                       kCheckpointVersion)));
    const std::uint32_t zero = 0;
    std::memcpy(&b[16], &zero, 4);
    CHECK_THAT(refused(b), Catch::Contains("format version 0"));
  }
  SECTION("not a checkpoint") {
    CHECK_THAT(refused(std::string(good.size(), 'x')), Catch::Contains("wrong magic"));
  }
  SECTION("stored parameters out of range, with a valid CRC") {
    std::string b = good;
    const auto at = b.find("e = 0.88");
    REQUIRE(at != std::string::npos);
    b.replace(at, 8, "e = 1.88");
    reseal(b);
    CHECK_THAT(refused(b), Catch::Contains("contact.e") && Catch::Contains("out of range"));
  }
  SECTION("a changed particle count, with a valid CRC") {
    std::string b = good;
    const auto at = b.find("\"n_particles\":");
    REQUIRE(at != std::string::npos);
    b[at + 14] = b[at + 14] == '9' ? '1' : char(b[at + 14] + 1);
    reseal(b);
    CHECK_THAT(refused(b), Catch::Contains("array 'x' has"));
  }
}

TEST_CASE("a periodic z is written as version 3 and an open one as version 2", "[checkpoint]") {
  const Params P = test::small_cell(20);
  System s = build_stick_slip(P);
  auto version_of = [](const std::string& b) {
    std::uint32_t v = 0;
    std::memcpy(&v, &b[16], 4);
    return v;
  };
  const std::string open = checkpoint_bytes(s, P, {{"kind", "test"}});
  CHECK(version_of(open) == 2u);
  CHECK(open.find("\"Lz\"") == std::string::npos);  // version 2 bytes as before the periodic z
  CHECK(load_checkpoint_bytes(open, "open").system.box.Lz == 0.0);
  s.box.Lz = 17.25;
  const std::string periodic = checkpoint_bytes(s, P, {{"kind", "test"}});
  CHECK(version_of(periodic) == 3u);
  CHECK(load_checkpoint_bytes(periodic, "periodic").system.box.Lz == 17.25);
  // A version 2 file cannot claim a periodic z (nor version 3 an open one).
  std::string b = periodic;
  const std::uint32_t two = 2;
  std::memcpy(&b[16], &two, 4);
  reseal(b);
  try {
    load_checkpoint_bytes(b, "claims");
    FAIL("accepted");
  } catch (const CheckpointError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("version 3 holds a periodic z"));
  }
}

TEST_CASE("a checkpoint naming an unknown scene is refused and one without a scene is the stick-slip one",
          "[checkpoint][scene]") {
  const Params P = test::small_cell(20);
  const std::string good = checkpoint_bytes(build_stick_slip(P), P, {{"kind", "test"}});
  std::string b = good;
  const std::string kind = "\"scene\":\"stick_slip\"";
  const auto at = b.find(kind);
  REQUIRE(at != std::string::npos);
  b.replace(at, kind.size(), "\"scene\":\"stick_slop\"");  // same length: the header's size holds
  reseal(b);
  CHECK_THAT(refused(b), Catch::Contains("unknown scene 'stick_slop'"));
  // An older file (no scene, no contact table): the stick-slip scene of its parameters.
  b = good;
  const auto key = b.find("\"scene\":");
  b[key + 1] = 'X';  // "Xcene": an unknown key, ignored
  const auto table = b.find("\"contact_table\":");
  b[table + 1] = 'X';
  reseal(b);
  const Checkpoint c = load_checkpoint_bytes(b, "older");
  CHECK(c.system.scene == SceneKind::stick_slip);
  CHECK(c.system.contact.k_n == P.contact.k_n);
  CHECK(c.system.contact.eta_grain_grain() == build_stick_slip(P).contact.eta_grain_grain());
}

TEST_CASE("every single-byte corruption of a checkpoint is refused", "[checkpoint][property]") {
  const Params P = test::small_cell(20);
  const std::string good = checkpoint_bytes(build_stick_slip(P), P, {{"kind", "test"}});
  rc::prop("flip one byte anywhere", [&] {
    const auto at = *rc::gen::inRange<std::size_t>(0, good.size());
    const auto mask = *rc::gen::inRange<int>(1, 256);
    std::string b = good;
    b[at] = char(std::uint8_t(b[at]) ^ std::uint8_t(mask));
    RC_ASSERT_THROWS_AS(load_checkpoint_bytes(b, "flipped"), CheckpointError);
  });
}

TEST_CASE("grains of their own sizes and materials, walls and gravity are written as version 4 and resume bitwise",
          "[checkpoint][polydisperse][walls]") {
  // A gas of size ratio 1:2 and two materials (hertz_material, mindlin)
  // falling on a floor (material 2) under gravity: the radii, masses,
  // materials, walls, gravity and the walls' histories travel in a version 4
  // checkpoint, and a run resumed from it is bitwise the uninterrupted one.
  test::PolydisperseSpec sp;
  sp.N = 120;
  sp.phi = 0.15;
  sp.w_rms = 1.0;
  System s = test::polydisperse_gas(sp);
  s.box.Lz = 0.0;  // open in z: a wall below
  Params P;
  P.contact.normal = "hertz_material";
  P.contact.damping = "tsuji";
  P.contact.e = 0.7;
  P.contact.mu = 0.4;
  P.contact.tangential = "mindlin";
  P.contact.gamma_t_ratio = 0.5;
  P.materials = {MaterialParams{5e4, 0.3}, MaterialParams{2e4, 0.25}};
  P.integrate.dt = 0.002;
  P.integrate.max_overlap = 0.3;
  s.contact = contact_model_for(P);
  give_own_sizes(s, s.p.radius, s.p.mass);
  for (std::size_t i = 0; i < s.p.size(); ++i) s.p.material.push_back(std::uint8_t(i % 2));
  give_walls(s, {Wall{-1.0, +1, 1}});
  s.gravity[2] = -1.0;
  CellListEngine engine(engine_config_for(s, P.integrate));
  evaluate_forces(s, engine);
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  for (int k = 0; k < 1500; ++k) velocity_verlet_step(s, engine, cfg);
  REQUIRE(!s.wall_history.empty());  // grains lie on the floor, with friction
  const std::string bytes = checkpoint_bytes(s, P, {{"kind", "test"}});
  std::uint32_t version = 0;
  std::memcpy(&version, &bytes[16], 4);
  CHECK(version == 4u);
  Checkpoint c = load_checkpoint_bytes(bytes, "memory");
  CHECK(first_difference(c.system, s).empty());
  CHECK(c.system.p.material == s.p.material);
  CHECK(c.system.wall_history.pair == s.wall_history.pair);
  CHECK(c.system.walls.size() == 1);
  CHECK(c.system.walls[0].material == 1);
  CHECK(c.system.gravity[2] == -1.0);
  CHECK(c.system.contact.material_pairs[0][1].k_hertz == s.contact.material_pairs[0][1].k_hertz);
  System resumed = c.system;
  CellListEngine e2(engine_config_for(resumed, P.integrate));
  // (the forces are part of the state: the step starts from the checkpoint's)
  for (int k = 0; k < 500; ++k) { velocity_verlet_step(s, engine, cfg); velocity_verlet_step(resumed, e2, cfg); }
  CHECK(first_difference(resumed, s).empty());
  // A version 3 file cannot claim them.
  std::string b = bytes;
  const std::uint32_t three = 3;
  std::memcpy(&b[16], &three, 4);
  reseal(b);
  CHECK_THROWS_WITH(load_checkpoint_bytes(b, "claims"), Catch::Contains("version 4 holds them"));
}
