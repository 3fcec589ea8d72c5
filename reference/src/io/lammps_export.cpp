#include "granref/io/lammps_export.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "granref/io/output.hpp"

namespace granref {

LammpsExport export_lammps(const System& s, const Params& P, const std::string& dir, long long steps,
                           long long dump_every) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const Particles& p = s.p;
  const double d = s.contact.d;
  const double density = s.m / (M_PI * d * d * d / 6.0);  // every particle has mass m
  double zlo = 1e300, zhi = -1e300;
  for (double z : p.z) { zlo = std::min(zlo, z); zhi = std::max(zhi, z); }
  std::string data = "LAMMPS data file written by granref " GRANREF_VERSION "\n\n";
  data += fmt::format("{} atoms\n3 atom types\n\n", p.size());
  data += fmt::format("0 {} xlo xhi\n0 {} ylo yhi\n{} {} zlo zhi\n\nAtoms # sphere\n\n", s.box.Lx, s.box.Ly,
                      zlo - 2 * d, zhi + 2 * d);
  // Image flags: the unwrapped positions, so that LAMMPS' xcm(top,x) (the
  // spring's anchor) and fix rigid see the plate whole after members crossed a face.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ix = std::floor(p.x[i] / s.box.Lx), iy = std::floor(p.y[i] / s.box.Ly);
    const double x = p.x[i] - s.box.Lx * ix;
    const double y = p.y[i] - s.box.Ly * iy;
    data += fmt::format("{} {} {} {} {} {} {} {} {} 0\n", i + 1, int(p.body[i]) + 1, d, density, x, y, p.z[i],
                        (long long)ix, (long long)iy);
  }
  data += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    data += fmt::format("{} {} {} {} {} {} {}\n", i + 1, p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]);
  LammpsExport out;
  out.data = (fs::path(dir) / "scene.data").string();
  write_file_atomic(out.data, data);

  const double m_gg = s.contact.m_eff_grain_grain();
  out.gamma_n = s.contact.eta_grain_grain() / m_gg;
  const std::size_t n_top = s.top.end - s.top.begin;
  // The spring end starts at X_end; X in LAMMPS is the top plate's centre of mass,
  // granref's X is its reference point: the offset is the members' mean offset.
  double ox = 0.0;
  for (double o : s.top.ox) ox += o / double(n_top);
  const bool has_top = n_top > 0, has_fixed = s.bottom_end > s.bottom_begin;  // a collision scene: no top plate, perhaps no fixed sphere
  std::string deck;
  deck += fmt::format("# granref {}: the stick-slip scene of granref, for LAMMPS (docs/performance.md)\n", GRANREF_VERSION);
  deck += "units lj\natom_style sphere\ndimension 3\nboundary p p m\nnewton on\ncomm_modify vel yes\n";
  deck += "read_data scene.data\n";
  deck += "group grains type 1\ngroup bottom type 2\ngroup top type 3\n";
  const auto& tan = s.contact.tangential;
  if (s.contact.friction())  // Silbert's law: shear history, k_t, gamma_t per unit m_eff, Coulomb mu (dampflag 1)
    deck += fmt::format("pair_style gran/hooke/history {} {} {} {} {} 1\npair_coeff * *\n", s.contact.k_n, tan.k_t,
                        out.gamma_n, tan.gamma_t, tan.mu);
  else
    deck += fmt::format("pair_style gran/hooke {} 0.0 {} 0.0 0.0 0\npair_coeff * *\n", s.contact.k_n, out.gamma_n);
  deck += fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 3 3\n",
                      P.integrate.skin);
  deck += fmt::format("timestep {}\n", P.integrate.dt);
  if (has_top) {
    deck += fmt::format("variable Xend equal {}+{}*time\n", s.X_end + ox, s.V_d);
    deck += fmt::format("variable fx equal {}*(v_Xend-xcm(top,x))/{}\n", s.k_m, n_top);
    deck += fmt::format("variable fz equal {}\n", -s.pressure_force / double(n_top));
    deck += "fix drive top addforce v_fx 0.0 v_fz\n";
    deck += "fix plate top rigid single force * on off on torque * off off off\n";
  }
  deck += "fix move grains nve/sphere\n";
  // Frozen: pair gran then takes m_eff = m for grain-plate pairs, as granref's immovable spheres.
  if (has_fixed) deck += "fix still bottom freeze\n";
  if (dump_every > 0)
    deck += fmt::format("dump forces all custom {} dump.forces id type x y z vx vy vz omegax omegay omegaz fx fy fz "
                        "tqx tqy tqz\ndump_modify forces sort id format float %.17g\n",
                        dump_every);
  deck += "thermo 1000\nthermo_style custom step time ke pe\n";
  deck += fmt::format("run {}\n", steps);
  out.deck = (fs::path(dir) / "in.granref").string();
  write_file_atomic(out.deck, deck);
  return out;
}

}  // namespace granref
