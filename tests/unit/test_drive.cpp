// The driven run end to end on a small cell: outputs written, well formed and
// carrying their parameters; an unstable run stops with a clear message and
// keeps what it wrote.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granref/io/case_file.hpp"
#include "granref/protocol/drive.hpp"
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

TEST_CASE("a run with dt too large for k_n stops with a clear message and keeps its outputs", "[drive]") {
  Params P = test::small_cell(60);
  P.integrate.dt = 0.2;  // ~0.35 steps per contact: the grains pass through each other
  P.output.dir = test::scratch_dir("unstable").string();
  fs::remove_all(P.output.dir);
  try {
    const DriveReport rep = run_driven(P);
    INFO(rep.error);
    CHECK(rep.error.find("unstable at step") != std::string::npos);
    CHECK(rep.error.find("dt = 0.2 is too large for k_n") != std::string::npos);
    CHECK(fs::exists(P.output.dir + "/run.json"));
  } catch (const std::runtime_error& e) {
    // Preparing already diverged: the guard's message must still say why.
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("too large for k_n") != std::string::npos);
  }
}
