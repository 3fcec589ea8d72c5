#include "granref/io/lammps_export.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "granref/io/output.hpp"

namespace granref {

namespace {

// scene.data for atom_style sphere (LAMMPS) and granular (LIGGGHTS): the same columns.
std::string data_file(const System& s) {
  const Particles& p = s.p;
  const double d = s.contact.d;
  const double density = s.m / (M_PI * d * d * d / 6.0);  // every particle has mass m
  const bool pz = s.box.periodic_z();
  double zlo = 1e300, zhi = -1e300;
  for (double z : p.z) { zlo = std::min(zlo, z); zhi = std::max(zhi, z); }
  const Box& b = s.box;
  if (pz) { zlo = b.zlo; zhi = b.zlo + b.Lz; } else { zlo -= 2 * d; zhi += 2 * d; }
  std::string data = "LAMMPS data file written by granref " GRANREF_VERSION "\n\n";
  data += fmt::format("{} atoms\n3 atom types\n\n", p.size());
  data += fmt::format("{} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n\nAtoms # sphere\n\n", b.xlo, b.xlo + b.Lx, b.ylo,
                      b.ylo + b.Ly, zlo, zhi);
  // Image flags: the unwrapped positions, so that xcm(top,x) (the spring's
  // anchor) and fix rigid see the plate whole after members crossed a face.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ix = b.image(p.x[i], 0), iy = b.image(p.y[i], 1), iz = b.image(p.z[i], 2);
    data += fmt::format("{} {} {} {} {} {} {} {} {} {}\n", particle_id(s, i), int(p.body[i]) + 1, d, density,
                        b.wrap(p.x[i], 0), b.wrap(p.y[i], 1), b.wrap(p.z[i], 2), (long long)ix, (long long)iy,
                        (long long)iz);
  }
  data += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {  // the top plate's members: the plate's velocity
    const Velocity v = state_velocity(s, i);
    data += fmt::format("{} {} {} {} {} {} {}\n", particle_id(s, i), v.x, v.y, v.z, p.wx[i], p.wy[i], p.wz[i]);
  }
  return data;
}

// Both codes' boundary line: periodic in x and y; z periodic as the box's, else open (m).
std::string boundary(const System& s) { return fmt::format("boundary p p {}\n", s.box.periodic_z() ? "p" : "m"); }

// Both codes' decks read the data file and name the groups by granref's body kinds.
constexpr const char* read_and_group =
    "read_data scene.data\ngroup grains type 1\ngroup bottom type 2\ngroup top type 3\n";

// What follows the pair style in both codes' decks: neighbours, the step, the
// plate, the integration, the dump and the run.
// liggghts: LIGGGHTS' older dialect (one dump format for the whole row, no thermo keyword time).
std::string deck_tail(const System& s, const Params& P, long long steps, long long dump_every, long long series_every,
                      bool liggghts) {
  const std::size_t n_top = s.top.end - s.top.begin;
  // The spring end starts at X_end; X there is the top plate's centre of mass,
  // granref's X is its reference point: the offset is the members' mean offset.
  double ox = 0.0;
  for (double o : s.top.ox) ox += o / double(n_top);
  const bool has_top = n_top > 0, has_fixed = s.bottom_end > s.bottom_begin;  // a collision scene: no top plate
  std::string deck;
  deck += fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 3 3\n",
                      P.integrate.skin);
  deck += fmt::format("timestep {}\n", P.integrate.dt);
  if (has_top) {
    // The plate's unwrapped centre of mass. LAMMPS' fix rigid keeps its
    // members' image flags, so the group's xcm is whole; LIGGGHTS' does not,
    // and its xcm jumps by Lx when the plate crosses the periodic x face (the
    // spring then pulls by k_m Lx and the plate runs away): there the rigid
    // body's own position (column 1 of fix rigid's array) and image count
    // (column 13) give it.
    const std::string X = liggghts ? "(f_plate[1][1]+f_plate[1][13]*lx)" : "xcm(top,x)";
    deck += fmt::format("variable Xend equal {}+{}*time\n", s.X_end + ox, s.V_d);
    deck += fmt::format("variable fx equal {}*(v_Xend-{})/{}\n", s.k_m, X, n_top);
    deck += fmt::format("variable fz equal {}\n", -s.pressure_force / double(n_top));
    deck += "fix drive top addforce v_fx 0.0 v_fz\n";
    deck += "fix plate top rigid single force * on off on torque * off off off\n";
    if (series_every > 0) {
      deck += fmt::format("variable pstep equal step\nvariable pX equal {0}\nvariable pVX equal vcm(top,x)\n"
                          "variable pF equal {1}*(v_Xend-{0})\n", X, s.k_m);
      deck += fmt::format("fix series all print {} \"${{pstep}} ${{pX}} ${{pVX}} ${{pF}}\" file plate.series screen no "
                          "title \"# step X VX F_spring\"\n", series_every);
    }
  }
  deck += "fix move grains nve/sphere\n";
  // Frozen: the pair style then takes m_eff = m against these, as granref's immovable spheres.
  if (has_fixed) deck += "fix still bottom freeze\n";
  if (dump_every > 0) {
    deck += fmt::format("dump forces all custom {} dump.forces id type x y z vx vy vz omegax omegay omegaz fx fy fz "
                        "tqx tqy tqz\n", dump_every);
    if (liggghts) {
      std::string f = "%d %d";
      for (int k = 0; k < 15; ++k) f += " %.17g";
      deck += "dump_modify forces sort id format \"" + f + "\"\n";
    } else {
      deck += "dump_modify forces sort id format float %.17g\n";
    }
  }
  deck += liggghts ? "thermo 1000\n" : "thermo 1000\nthermo_style custom step time ke pe\n";  // LIGGGHTS: its default columns
  deck += fmt::format("run {}\n", steps);
  return deck;
}

// Writes <dir>/scene.data and <dir>/in.granref (atomically).
LammpsExport write_scene(const System& s, const std::string& dir, const std::string& deck) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  LammpsExport out;
  out.data = (fs::path(dir) / "scene.data").string();
  write_file_atomic(out.data, data_file(s));
  out.deck = (fs::path(dir) / "in.granref").string();
  write_file_atomic(out.deck, deck);
  return out;
}

// The pair style of granref's contact model in LAMMPS. gran/hooke(/history)
// and gran/hertz/history take one gamma_n (granref's mass_velocity damping);
// gran/hertz/history writes the Hertzian factor as sqrt(delta R_i R_j /
// (R_i + R_j)) = sqrt(delta d / 4), granref as sqrt(delta / d), so every
// coefficient is granref's times 2/d (contact/hertz.hpp). A rolling model
// needs pair granular: hooke with mass_velocity damping, the tangential
// linear_history (its damping as a multiple of the normal one:
// gamma_t / gamma_n) and rolling sds (k_r, gamma_r, mu_r); it rotates the
// histories and puts the tangential torque's lever at R - delta/2 where
// granref projects and uses R (docs/model.md "Rolling resistance").
std::string pair_style(const contact::ContactModel& c, double gamma_n) {
  const auto& tan = c.tangential;
  if (c.rolling_on()) {
    if (c.normal != contact::Normal::hooke)
      throw LawNotExported("export-lammps: a rolling model is exported with pair granular's hooke only");
    return fmt::format("pair_style granular\npair_coeff * * hooke {} {} tangential linear_history {} {} {} "
                       "damping mass_velocity rolling sds {} {} {}\n",
                       c.k_n, gamma_n, tan.k_t, tan.gamma_t / gamma_n, tan.mu, c.roll.k_r, c.roll.gamma_r, c.roll.mu_r);
  }
  if (c.normal == contact::Normal::hertz) {
    const double f = 2.0 / c.d;
    return fmt::format("pair_style gran/hertz/history {} {} {} {} {} 1\npair_coeff * *\n", f * c.k_n, f * tan.k_t,
                       f * gamma_n, f * tan.gamma_t, tan.mu);
  }
  if (c.friction())  // Silbert's law: shear history, k_t, gamma_t per unit m_eff, Coulomb mu (dampflag 1)
    return fmt::format("pair_style gran/hooke/history {} {} {} {} {} 1\npair_coeff * *\n", c.k_n, tan.k_t, gamma_n,
                       tan.gamma_t, tan.mu);
  return fmt::format("pair_style gran/hooke {} 0.0 {} 0.0 0.0 0\npair_coeff * *\n", c.k_n, gamma_n);
}

}  // namespace

LammpsExport export_lammps(const System& s, const Params& P, const std::string& dir, long long steps,
                           long long dump_every, long long series_every) {
  const double gamma_n = s.contact.eta_grain_grain() / s.contact.m_eff_grain_grain();
  std::string deck;
  deck += fmt::format("# granref {}: a granref state, for LAMMPS (docs/validation-of-other-codes.md)\n", GRANREF_VERSION);
  deck += "units lj\natom_style sphere\ndimension 3\n" + boundary(s) + "newton on\ncomm_modify vel yes\n";
  deck += read_and_group;
  deck += pair_style(s.contact, gamma_n);
  deck += deck_tail(s, P, steps, dump_every, series_every, false);
  LammpsExport out = write_scene(s, dir, deck);
  out.gamma_n = gamma_n;
  return out;
}

LammpsExport export_liggghts(const System& s, const Params& P, const std::string& dir, long long steps,
                             long long dump_every, long long series_every) {
  const auto& t = s.contact;
  // Per pair of atom types (1 grain, 2 fixed, 3 top plate) as granref's table has them.
  auto matrix = [&](const char* name, auto value) {
    std::string m = fmt::format("fix {0} all property/global {0} peratomtypepair {1}", name, n_body_kinds);
    for (int a = 0; a < n_body_kinds; ++a)
      for (int b = 0; b < n_body_kinds; ++b) m += fmt::format(" {}", value(a, b));
    return m + "\n";
  };
  std::string deck;
  deck += fmt::format("# granref {}: a granref state, for LIGGGHTS (docs/validation-of-other-codes.md)\n", GRANREF_VERSION);
  deck += "units lj\natom_style granular\natom_modify map array\ndimension 3\n" + boundary(s) +
          "newton off\ncommunicate single vel yes\n";
  deck += read_and_group;
  deck += matrix("kn", [&](int, int) { return t.k_n; });
  deck += matrix("kt", [&](int, int) { return t.friction() ? t.tangential.k_t : 0.0; });
  deck += matrix("gamman_abs", [&](int a, int b) { return t.eta[a][b]; });
  deck += matrix("gammat_abs", [&](int a, int b) { return t.m_eff[a][b] * t.tangential.gamma_t; });
  deck += matrix("coefficientFriction", [&](int, int) { return t.tangential.mu; });
  // hooke/stiffness with absolute damping: f_n = k_n delta - eta v_n with eta per type
  // pair, granref's restitution damping exactly; the history's tangential spring.
  if (t.normal != contact::Normal::hooke || t.rolling_on())
    throw LawNotExported("export-liggghts: only the hooke normal model without rolling is exported to LIGGGHTS (this "
                         "state's law: " + std::string(contact::name_of(t.normal)) +
                         (t.rolling_on() ? " with rolling" : "") + ")");
  deck += fmt::format("pair_style gran model hooke/stiffness tangential history absolute_damping on "
                      "tangential_damping {} limitForce {}\npair_coeff * *\n",
                      t.tangential.gamma_t > 0.0 ? "on" : "off", t.clamp ? "on" : "off");
  deck += deck_tail(s, P, steps, dump_every, series_every, true);
  return write_scene(s, dir, deck);
}

}  // namespace granref
