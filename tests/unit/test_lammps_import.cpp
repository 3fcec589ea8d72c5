// granref import-lammps: a data file granref wrote comes back as the same
// state, and files granref cannot represent are refused with the line and reason.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/lammps_export.hpp"
#include "granref/io/lammps_import.hpp"
#include "granref/scene/agitate.hpp"
#include "granref/scene/stick_slip.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;

TEST_CASE("a state exported to a LAMMPS data file imports as the same state", "[io][lammps]") {
  Params P = test::small_cell(60);
  P.contact.mu = 0.5;
  System s = build_stick_slip(P);
  agitate_grains(s, 3, 11, 0.3, 0.6);
  s.p.x[0] += 3.5 * P.scene.Lx;  // an unwrapped grain, several images away
  s.top.VX = 0.02;
  s.top.VZ = -0.01;
  sync_top_plate(s);
  const auto dir = test::scratch_dir("lammps-import");
  export_lammps(s, P, dir.string(), 0);
  const ImportedState got = import_lammps_data((dir / "scene.data").string(), P);
  const System& t = got.system;
  REQUIRE(t.p.size() == s.p.size());
  CHECK(t.n_grains == s.n_grains);
  CHECK(t.bottom_begin == s.bottom_begin);
  CHECK(t.bottom_end == s.bottom_end);
  CHECK(t.top.begin == s.top.begin);
  CHECK(t.top.end == s.top.end);
  CHECK(t.top.M == Approx(s.top.M).epsilon(1e-14));  // the members' masses summed
  CHECK(t.top.VX == s.top.VX);
  CHECK(t.top.VZ == s.top.VZ);
  CHECK(got.params.scene.N == P.scene.N);
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    CHECK(t.p.body[i] == s.p.body[i]);
    // wrapped into the box and unwrapped by the image flag: a rounding of Lx * ix
    CHECK(t.p.x[i] == Approx(s.p.x[i]).margin(1e-13 * (1 + std::abs(s.p.x[i]))));
    CHECK(t.p.y[i] == Approx(s.p.y[i]).margin(1e-13 * (1 + std::abs(s.p.y[i]))));
    CHECK(t.p.z[i] == s.p.z[i]);
    CHECK(t.p.vx[i] == s.p.vx[i]);
    CHECK(t.p.wz[i] == s.p.wz[i]);
  }
  CHECK(t.contact.m_eff_of(Body::grain, Body::top_plate) == Approx(s.contact.m_eff_of(Body::grain, Body::top_plate)));
}

TEST_CASE("the top plate exports with the state's velocity and not its members' half-step entries", "[io][lammps]") {
  // After a velocity-Verlet step the members' own velocity entries hold the
  // half-step velocity of the step's force evaluation (sync_top_plate) and the
  // plate's VX, VZ the full-step one: the data file must carry the latter.
  Params P = test::small_cell(20);
  System s = build_stick_slip(P);
  s.top.VX = 0.02;
  s.top.VZ = -0.01;
  sync_top_plate(s);
  s.top.VX = 0.03;  // the second kick, members not re-synced
  s.top.VZ = -0.015;
  const auto dir = test::scratch_dir("lammps-export-plate");
  export_lammps(s, P, dir.string(), 0);
  const System t = import_lammps_data((dir / "scene.data").string(), P).system;
  CHECK(t.top.VX == 0.03);
  CHECK(t.top.VZ == -0.015);
}

namespace {
std::string write(const std::string& name, const std::string& text) {
  const auto dir = test::scratch_dir("lammps-import-bad");
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}
const std::string head = "title\n\n2 atoms\n2 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n\nAtoms # sphere\n\n";
}  // namespace

TEST_CASE("import-lammps refuses what granref cannot represent, naming the line", "[io][lammps]") {
  const Params P = test::small_cell(60);
  auto refused = [&](const std::string& body, const std::string& why) {
    const std::string path = write("bad.data", head + body);
    CHECK_THROWS_WITH(import_lammps_data(path, P), Catch::Contains(why));
  };
  refused("1 1 1 1.9 1 1 1\n2 1 1.2 1.9 3 3 3\n", "granref's grains are one size");
  refused("1 1 1 1.9 1 1 1\n2 1 1 2.5 3 3 3\n", "granref's grains have one mass");
  refused("1 1 1 1.9 1 1 1\n2 4 1 1.9 3 3 3\n", "bad.data:12: type 4");
  refused("1 1 1 1.9 1 1 1\n2 1 1 1.9 3 x 3\n", "bad.data:12: 'x' is not a finite number");
  refused("1 1 1 1.9 1 1 1\n", "the header says 2 atoms, the Atoms section has 1");
  refused("1 2 1 1.9 1 1 1\n2 2 1 1.9 3 3 3\n", "no atom of type 1");
  refused("1 1 1 1.9 1 1 1\n2 1 1 1.9 3 3 3\n\nBonds\n\n1 1 1 2\n", "section 'Bonds' is not read");
  CHECK_THROWS_WITH(import_lammps_data("/nonexistent.data", P), Catch::Contains("cannot read"));
}
