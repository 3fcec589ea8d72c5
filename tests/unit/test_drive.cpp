// The driven run end to end on a small cell: outputs written, well formed and
// carrying their parameters; an unstable run stops with a clear message and
// keeps what it wrote.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granref/protocol/state.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/core/errors.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/scene/stick_slip.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;
namespace fs = std::filesystem;
using test::slurp;


TEST_CASE("a short driven run writes its series, catalogue, dump and parameters", "[drive]") {
  Params P = test::small_cell(60);
  P.run.t_max = 10.0;
  P.run.dump_every = 5.0;
  P.output.dir = test::scratch_dir("drive").string();
  fs::remove_all(P.output.dir);
  const DriveReport rep = run_driven(P);
  CHECK(rep.error.empty());
  CHECK(rep.t_end == Approx(10.0));
  // The report lists exactly the run's outputs, each on disk (a missing name, an
  // extra or an empty list fails here, not only a missing file).
  const std::string stem = P.output.dir + "/run";
  CHECK(rep.files == std::vector<std::string>{stem + ".series.tsv", stem + ".slips.tsv", stem + ".json",
                                              stem + ".pvd", stem + ".dump"});
  for (const auto& f : rep.files) CHECK(fs::exists(f));
  const std::string series = slurp(P.output.dir + "/run.series.tsv");
  CHECK(series.find("# t\tX\tVX\tZ") != std::string::npos);
  CHECK(std::count(series.begin(), series.end(), '\n') == 3 + 11);  // 2 comments + header + t = 0..10
  const auto j = nlohmann::json::parse(slurp(P.output.dir + "/run.json"));
  CHECK(j["parameters"] == params_to_json(P));
  CHECK(j["outcome"]["status"] == "completed");
  CHECK(j["derived"]["contacts"]["grain-grain"]["m_eff"] == 0.5);
  const std::string dump = slurp(P.output.dir + "/run.dump");
  CHECK(dump.find("ITEM: ATOMS id type x y z vx vy vz radius") != std::string::npos);
  CHECK(!fs::exists(P.output.dir + "/run.series.tsv.partial"));
  // VTK XML beside the dump: a frame per dump frame (t = 0, 5, 10), listed in the .pvd with its time.
  const std::string pvd = slurp(P.output.dir + "/run.pvd");
  CHECK(pvd.find("<DataSet timestep=\"5\" part=\"0\" file=\"run.000001.vtu\"/>") != std::string::npos);
  CHECK(std::count(pvd.begin(), pvd.end(), '\n') == 5 + 3);  // 5 lines of XML around the frames
  const std::string vtu = slurp(P.output.dir + "/run.000002.vtu");
  CHECK(vtu.find(fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"0\">", rep.final_state.p.size())) !=
        std::string::npos);
  CHECK(vtu.find("Name=\"velocity\" NumberOfComponents=\"3\"") != std::string::npos);
  CHECK(vtu.rfind("</VTKFile>") != std::string::npos);
}

TEST_CASE("a dt too large for k_n is refused before the run naming dt and t_c - allowed it stops unstable",
          "[drive]") {
  Params P = test::small_cell(60);
  P.integrate.dt = 0.2;  // ~0.35 steps per contact: the grains pass through each other while settling
  P.output.dir = test::scratch_dir("unstable-prepare").string();
  fs::remove_all(P.output.dir);
  // t_c = pi / sqrt(2 k_n - (eta/(2 m_eff))^2) = 0.0703 at k_n = 1000, e = 0.88
  CHECK_THROWS_AS(run_driven(P), InputError);
  CHECK_THROWS_WITH(run_driven(P), Catch::Contains("integrate.dt = 0.2 resolves the grain-grain contact (t_c = 0.0703063") &&
                                       Catch::Contains("accepted dt <= t_c / 10 = 0.00703063"));
  CHECK((!fs::exists(P.output.dir) || fs::is_empty(P.output.dir)));  // refused before any output
  // 9.5 steps per contact: refused; 10.5: runs (the bound is t_c / 10)
  const double t_c = shortest_contact_time(P);
  P.integrate.dt = t_c / 9.5;
  CHECK_THROWS_AS(check_steps_per_contact(P), InputError);
  P.integrate.dt = t_c / 10.5;
  CHECK_NOTHROW(check_steps_per_contact(P));
  P.replica.dt = t_c / 9.5;  // a replica's own step too
  CHECK_THROWS_WITH(check_steps_per_contact(P), Catch::StartsWith("replica.dt = "));
  P.replica.dt = 0.0;
  // The key that allows it: the run starts, and the guard stops it.
  P.integrate.dt = 0.2;
  P.integrate.allow_coarse_step = true;
  CHECK_THROWS_WITH(run_driven(P), Catch::Contains("dt = 0.2 is too large for k_n"));
}

TEST_CASE("model H's shortest contact is that of its stiffness at the overlap bound", "[drive]") {
  Params P = test::small_cell(60);
  P.contact.normal = "hertz";
  P.integrate.max_overlap = 0.04;
  // 3/2 k_n sqrt(0.04) = 0.3 k_n, its eta sqrt(0.04) = 0.2 eta: hooke's half-period at those
  const double eta = contact::eta_for(P.contact.e, 0.5 * P.scene.m, P.contact.k_n);
  const double expected = contact::contact_time(0.3 * P.contact.k_n, 0.2 * eta, 0.5 * P.scene.m);
  CHECK(shortest_contact_time(P) == Approx(expected).epsilon(1e-14));  // the same formula: round-off only
}

TEST_CASE("a drive that goes unstable stops with a clear message and keeps its outputs and last good checkpoint",
          "[drive]") {
  Params P = test::small_cell(60);
  P.run.t_max = 40.0;
  P.run.stop_after_slips = 0;
  P.run.checkpoint_every = 5.0;
  P.output.dir = test::scratch_dir("unstable-drive").string();
  fs::remove_all(P.output.dir);
  struct Killed {};
  CHECK_THROWS_AS(run_driven(P, [](const char* phase, double t, double) {
                    if (std::string(phase) == "drive" && t >= 12.0) throw Killed{};
                  }),
                  Killed);
  // The run's last rolling checkpoint, with dt raised far beyond the contact time.
  const std::string latest = P.output.dir + "/run.latest.ckpt";
  Checkpoint c = load_checkpoint(latest);
  const double t_good = c.system.t;
  c.params.integrate.dt = 0.2;
  c.params.run.t_max = 1e6;  // the loop runs to step t_max / dt: past the steps already done at dt = 0.005
  write_checkpoint(latest, c.system, c.params, c.protocol);
  const DriveReport rep = resume_driven(latest);
  INFO(rep.error);
  CHECK(rep.error.find("unstable at step") != std::string::npos);
  CHECK(rep.error.find("dt = 0.2 is too large for k_n") != std::string::npos);
  CHECK(fs::exists(P.output.dir + "/run.json"));          // the outputs up to the failure are committed
  CHECK(fs::exists(P.output.dir + "/run.series.tsv"));
  // The guard trips within a few steps, before the next rolling checkpoint (25 steps at dt = 0.2):
  // the checkpoint left is the last good state.
  CHECK(load_checkpoint(latest).system.t == t_good);
}
