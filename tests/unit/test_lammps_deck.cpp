// A user's LAMMPS deck read for its law (io/lammps_deck.hpp): what it gives,
// and what granref cannot express refused, naming the file and the line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "granref/io/lammps_deck.hpp"
#include "granref/io/lammps_export.hpp"
#include "granref/scene/binary_collision.hpp"
#include "support/files.hpp"

using namespace granref;

namespace {
std::string deck(const std::string& name, const std::string& text) {
  const auto dir = test::scratch_dir("lammps-deck");
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}
const std::string head = "units lj\natom_style sphere\nboundary p p f\nregion box block 0 10 0 10 0 10\n"
                         "create_box 1 box\nfix move all nve/sphere\n";
}  // namespace

TEST_CASE("a deck's gran/* law, step, walls and gravity become granref's parameters", "[io][lammps][deck]") {
  const LammpsDeck d = read_lammps_deck(
      deck("hooke.in", head + "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.4 1   # Silbert's\npair_coeff * *\n"
                              "timestep 0.002\nfix floor all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.4 1 "
                              "zplane 0.0 12.0\nfix g all gravity 9.81 vector 0 0 -2\nrun 100\n"),
      Params{});
  const ContactParams& c = d.params.contact;
  CHECK(c.normal == "hooke");
  CHECK(c.k_n == 2000.0);
  CHECK(c.damping == "mass_velocity");
  CHECK(c.gamma_n == 50.0);
  CHECK(c.mu == 0.4);
  CHECK(c.kt_over_kn == Approx(2.0 / 7.0).epsilon(1e-15));  // Kt NULL: 2/7 Kn
  CHECK(c.gamma_t == 25.0);                                  // gamma_t NULL: gamma_n / 2
  CHECK(d.params.integrate.dt == 0.002);
  REQUIRE(d.params.walls.size() == 2);
  CHECK(d.params.walls[0].side == "floor");
  CHECK(d.params.walls[1].side == "ceiling");
  CHECK(d.params.walls[1].z == 12.0);
  CHECK(d.params.gravity.z == Approx(-9.81).epsilon(1e-15));  // g along the unit vector
  const LammpsDeck h = read_lammps_deck(
      deck("hertz.in", head + "pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 0\npair_coeff * *\n"), Params{});
  CHECK(h.params.contact.normal == "hertz");
  CHECK(h.params.contact.lammps_coefficients);
  CHECK(h.params.contact.gamma_t == 0.0);  // dampflag 0
}

TEST_CASE("a deck's pair granular hertz/material gives granref's materials, one per type", "[io][lammps][deck]") {
  const std::string law = " damping tsuji tangential mindlin NULL 0.5 0.3\n";
  const LammpsDeck d = read_lammps_deck(
      deck("material.in", head + "pair_style granular\npair_coeff 1 1 hertz/material 1e4 0.7 0.3" + law +
                              "pair_coeff 2 2 hertz/material 5e3 0.7 0.25" + law),
      Params{});
  const ContactParams& c = d.params.contact;
  CHECK(c.normal == "hertz_material");
  CHECK(c.damping == "tsuji");
  CHECK(c.e == 0.7);
  CHECK(c.tangential == "mindlin");
  CHECK(c.mu == 0.3);
  CHECK(c.gamma_t_ratio == 0.5);
  REQUIRE(d.params.materials.size() == 2);
  CHECK(d.params.materials[1].E == 5e3);
  CHECK(d.params.materials[1].nu == 0.25);
}

TEST_CASE("a deck granref cannot express is refused, naming the file and the line", "[io][lammps][deck]") {
  auto refused = [](const std::string& name, const std::string& text, const std::string& why) {
    CHECK_THROWS_WITH(read_lammps_deck(deck(name, text), Params{}), Catch::Contains(why));
  };
  const std::string law = "pair_style gran/hooke/history 1000 NULL 10 NULL 0.5 1\npair_coeff * *\n";
  refused("viscous.in", head + law + "fix drag all viscous 0.1\n", "viscous.in:9: 'fix drag all viscous 0.1': fix viscous");
  refused("variable.in", head + "variable k equal 1000\npair_style gran/hooke/history ${k} NULL 10 NULL 0.5 1\n",
          "variable.in:8:");
  refused("lj.in", head + "pair_style lj/cut 2.5\n", "pair style lj/cut");
  refused("wall.in", head + law + "fix w all wall/gran hooke/history 1000 NULL 20 NULL 0.5 1 zplane 0 NULL\n",
          "the wall's law must be the pair style's");
  refused("xplane.in", head + law + "fix w all wall/gran hooke/history 1000 NULL 10 NULL 0.5 1 xplane 0 10\n",
          "normal to z");
  refused("velocity.in", head + "pair_style granular\npair_coeff * * hooke 1000 10 damping velocity tangential "
                                 "linear_history 285 0.5 0.5\n", "damping velocity");
  refused("dampflag.in", head + "pair_style gran/hooke/history 1000 NULL 10 NULL 0.5 1.7e13\npair_coeff * *\n",
          "dampflag '1.7e13': accepted 0 (no tangential damping) or 1");
  refused("none.in", head, "no pair_style");
  refused("2d.in", "dimension 2\n" + head + law, "three-dimensional");
  refused("nonve.in", "units lj\n" + law, "no fix nve/sphere");
}

TEST_CASE("contact.clamp reaches every exported LAMMPS style as limit_damping, and reads back", "[io][lammps][deck]") {
  // gran/hooke, gran/hooke/history, gran/hertz/history and pair granular (rolling): a clamped law
  // exported without limit_damping would run unclamped in LAMMPS (a restitution 0.50 for 0.55 at e = 0.5).
  struct Style {
    const char* name;
    contact::Normal normal;
    double mu;
    bool rolling;
  };
  for (const Style& st : {Style{"gran/hooke", contact::Normal::hooke, 0.0, false},
                          Style{"gran/hooke/history", contact::Normal::hooke, 0.5, false},
                          Style{"gran/hertz/history", contact::Normal::hertz, 0.5, false},
                          Style{"granular", contact::Normal::hooke, 0.5, true}})
    for (bool clamp : {false, true}) {
      BinaryCollisionSpec spec;
      spec.normal = st.normal;
      spec.mu = st.mu;
      spec.rolling = st.rolling;
      spec.mu_r = st.rolling ? 0.1 : 0.0;
      spec.clamp = clamp;
      spec.damping = contact::Damping::mass_velocity;
      const System s = binary_collision(spec);
      const auto dir = test::scratch_dir(std::string("lammps-clamp-") + (clamp ? "on-" : "off-") + std::to_string(int(st.normal)) +
                                         (st.rolling ? "r" : "") + (st.mu > 0 ? "f" : ""));
      const LammpsExport out = export_lammps(s, Params{}, dir.string(), 10, 10, 0);
      std::ifstream in(out.deck);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      INFO(st.name << ", clamp " << clamp << ":\n" << text);
      CHECK(text.find(std::string("pair_style ") + st.name) != std::string::npos);
      CHECK((text.find("limit_damping") != std::string::npos) == clamp);
      CHECK(read_lammps_deck(out.deck, Params{}).params.contact.clamp == clamp);
    }
}
