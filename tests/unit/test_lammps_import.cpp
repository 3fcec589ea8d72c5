// granref import-lammps: a data file granref wrote comes back as the same
// state (ids and box origin kept, types mapped to roles only when asked),
// and a file granref cannot represent, or one cut short, is refused with the
// line and the reason.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/lammps_data.hpp"
#include "granref/io/lammps_export.hpp"
#include "granref/scene/agitate.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/validate/lammps_state.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;

namespace {
// granref's own export numbers types 1 grain, 2 fixed, 3 top plate.
const ImportRoles kExportRoles{{2}, {3}, false};
ImportedState import_file(const std::string& path, const Params& P, const ImportRoles& roles = kExportRoles) {
  return state_from_lammps(read_lammps_data(path), P, roles, "the test's case");
}
}  // namespace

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
  const ImportedState got = import_file((dir / "scene.data").string(), P);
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
    CHECK(particle_id(t, i) == i + 1);  // the file's ids, granref's i + 1 here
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
  const System t = import_file((dir / "scene.data").string(), P).system;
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
const std::string head = "title\n\n2 atoms\n2 atom types\n-10 10 xlo xhi\n-5 5 ylo yhi\n0 10 zlo zhi\n\nAtoms # sphere\n\n";
const std::string two_atoms = "7 1 1 1.9 1 1 1\n3 2 1 1.9 3 3 3\n";
}  // namespace

TEST_CASE("import-lammps keeps ids, the box's origin, every type a grain unless mapped, and a periodic z if asked",
          "[io][lammps]") {
  const Params P = test::small_cell(60);
  const std::string path = write("two.data", head + two_atoms + "\nVelocities\n\n3 0 0 0.5 0 0 0\n7 0.1 0 0 0 0 1\n");
  SECTION("as they are: two mobile grains, ids 3 and 7, x in [-10, 10)") {
    const ImportedState st = import_file(path, P, ImportRoles{});
    const System& s = st.system;
    REQUIRE(s.n_grains == 2);
    CHECK(s.ids == std::vector<std::uint64_t>{3, 7});  // ascending id within the grains
    CHECK(s.box.xlo == -10.0);
    CHECK(s.box.ylo == -5.0);
    CHECK(s.box.Lx == 20.0);
    CHECK(s.box.wrap(15.0, 0) == -5.0);  // into [xlo, xlo + Lx)
    CHECK(!s.box.periodic_z());
    CHECK(s.p.vz[0] == 0.5);
    CHECK(s.p.wz[1] == 1.0);
    CHECK(st.params.scene.N == 2);
    const std::string all = [&] { std::string a; for (const auto& l : st.summary) a += l + "\n"; return a; }();
    CHECK_THAT(all, Catch::Contains("type 1: 1 grain, type 2: 1 grain"));
    CHECK_THAT(all, Catch::Contains("contact histories start at zero"));
    CHECK_THAT(all, Catch::Contains("no gravity, walls or fixes"));
    CHECK_THAT(all, Catch::Contains("--periodic-z"));
  }
  SECTION("type 2 fixed, z periodic") {
    const ImportedState st = import_file(path, P, ImportRoles{{2}, {}, true});
    CHECK(st.system.n_grains == 1);
    CHECK(st.system.ids == std::vector<std::uint64_t>{7, 3});  // grains first, then fixed spheres
    CHECK(st.system.box.Lz == 10.0);
    CHECK(st.system.box.zlo == 0.0);
  }
  SECTION("roles that name no type of the file are refused") {
    CHECK_THROWS_WITH(import_file(path, P, ImportRoles{{5}, {}, false}), Catch::Contains("type 5 is not one of"));
    CHECK_THROWS_WITH(import_file(path, P, ImportRoles{{2}, {2}, false}), Catch::Contains("both fixed and top plate"));
  }
}

TEST_CASE("import-lammps refuses what granref cannot represent, and a file cut short, naming the line",
          "[io][lammps]") {
  const Params P = test::small_cell(60);
  auto refused = [&](const std::string& text, const std::string& why) {
    const std::string path = write("bad.data", text);
    CHECK_THROWS_WITH(import_file(path, P, ImportRoles{}), Catch::Contains(why));
  };
  refused(head + "1 1 1 0 1 1 1\n2 1 1 1.9 3 3 3\n", "bad.data:11: diameter and density must be > 0");
  refused(head + "1 1 1 1.9 1 1 1\n2 4 1 1.9 3 3 3\n", "bad.data:12: type 4");
  refused(head + "1 1 1 1.9 1 1 1\n2 1 1 1.9 3 x 3\n", "bad.data:12: 'x' is not a finite number");
  refused(head + "1 1 1 1.9 1 1 1\n", "the header says 2 atoms, the Atoms section holds 1");
  refused(head + two_atoms + "\nBonds\n\n1 1 1 2\n", "section 'Bonds' is not read");
  refused(head + two_atoms + "\nVelocities\n\n7 0 0 0 0 0 0\n", "the Velocities section lists 1 of the 2 atoms");
  refused(head + two_atoms + "\nVelocities\n\n7 0 0 0 0 0 0\n7 0 0 0 0 0 0\n", "atom 7 is listed twice in Velocities");
  refused("title\n\n2 atoms\n2 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n", "no Atoms section");
  refused("title\n\n2000000000 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n",
          "the header claims 2000000000 atoms");  // refused before anything is stored
  refused(head + "1 1 1 1.9 1 1 1\n2 1 1 1.9 3 3 3\n3 1 1 1.9 5 5 5\n", "more Atoms rows than the header's 2 atoms");
  CHECK_THROWS_AS(read_lammps_data("/nonexistent.data"), DataFileError);
}

TEST_CASE("import-lammps gives atoms of many sizes and masses their own, and export writes them back", "[io][lammps]") {
  // Diameters 0.8 and 1.2 and two densities: every particle keeps its radius,
  // every grain its mass (density pi d^3 / 6), in granref's order with the
  // ids; the state exports to the same data file columns.
  Params P = test::small_cell(60);
  P.contact.damping = "mass_velocity";
  P.contact.gamma_n = 30.0;
  const std::string path =
      write("mixed.data", head + "7 1 0.8 1.9 1 1 1\n3 2 1.2 2.5 3 3 3\n\nVelocities\n\n3 0 0 0.5 0 0 0\n7 0.1 0 0 0 0 1\n");
  const ImportedState st = import_file(path, P, ImportRoles{});
  const System& s = st.system;
  REQUIRE(s.n_grains == 2);
  CHECK(s.contact.sizes == contact::Sizes::per_particle);
  CHECK(s.ids == std::vector<std::uint64_t>{3, 7});
  CHECK(s.p.radius == std::vector<double>{0.6, 0.4});
  CHECK(s.p.mass[0] == 2.5 * M_PI * 1.2 * 1.2 * 1.2 / 6.0);
  CHECK(s.p.mass[1] == 1.9 * M_PI * 0.8 * 0.8 * 0.8 / 6.0);
  CHECK(s.contact.reach == 1.2);
  const std::string all = [&] { std::string a; for (const auto& l : st.summary) a += l + "\n"; return a; }();
  CHECK_THAT(all, Catch::Contains("grains of their own sizes: diameters 0.8 to 1.2"));
  const auto dir = test::scratch_dir("lammps-export-mixed");
  export_lammps(s, st.params, dir.string(), 0);
  const System t = import_file((dir / "scene.data").string(), st.params).system;
  CHECK(t.ids == s.ids);
  CHECK(t.p.radius == s.p.radius);
  for (std::size_t i = 0; i < 2; ++i) CHECK(t.p.mass[i] == Approx(s.p.mass[i]).epsilon(1e-15));
  CHECK(t.p.vz[0] == 0.5);
  // restitution damping cannot be written for LAMMPS with own sizes: it names the key
  Params R = P;
  R.contact.damping = "restitution";
  R.contact.gamma_n = 0.0;
  const ImportedState rs = import_file(path, R, ImportRoles{});
  CHECK_THROWS_WITH(export_lammps(rs.system, rs.params, dir.string(), 0), Catch::Contains("mass_velocity"));
}
