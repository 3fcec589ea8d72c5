#include "granref/io/checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>
#include <fstream>
#include <sstream>

#include <boost/crc.hpp>
#include <fmt/format.h>

#include "granref/io/case_file.hpp"
#include "granref/io/output.hpp"

namespace granref {
namespace {

constexpr char kMagic[16] = {'G', 'R', 'A', 'N', 'R', 'E', 'F', '-', 'C', 'K', 'P', 'T', '\r', '\n', '\x1a', '\n'};
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "checkpoints are written little-endian");

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_array(std::string& out, const std::vector<T>& v) {
  if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

std::uint32_t crc32(const char* data, std::size_t n) {
  boost::crc_32_type crc;
  crc.process_bytes(data, n);
  return crc.checksum();
}

// The arrays, in file order. One table so writer and reader cannot disagree.
// S is System (the reader fills the arrays) or const System (writer, comparison).
// Version 1 (frictionless) had no rotation, torques or histories.
template <class S>
struct ArraySpec {
  template <class T>
  using Ptr = std::conditional_t<std::is_const_v<S>, const std::vector<T>*, std::vector<T>*>;
  const char* name;
  Ptr<double> f64 = nullptr;
  Ptr<Body> u8 = nullptr;
  Ptr<std::uint64_t> u64 = nullptr;
  Ptr<std::uint8_t> bytes = nullptr;  // small indices (the particles' materials), "u8" too
  const char* type() const { return f64 ? "f64" : (u8 || bytes) ? "u8" : "u64"; }
  std::size_t count() const { return f64 ? f64->size() : u8 ? u8->size() : bytes ? bytes->size() : u64->size(); }
  std::size_t element_bytes() const { return f64 ? 8 : (u8 || bytes) ? 1 : 8; }
  void* data() const {
    return f64 ? (void*)f64->data() : u8 ? (void*)u8->data() : bytes ? (void*)bytes->data() : (void*)u64->data();
  }
};
// The arrays a checkpoint holds; ids (import-lammps' particle ids) only when
// the state has them, the header's "ids" says so.
template <class S>
std::vector<ArraySpec<S>> arrays_of(S& s, std::uint32_t version = kCheckpointVersion, bool ids = false) {
  auto& p = s.p;
  using A = ArraySpec<S>;
  std::vector<A> a = {A{"x", &p.x}, A{"y", &p.y}, A{"z", &p.z}, A{"vx", &p.vx}, A{"vy", &p.vy}, A{"vz", &p.vz},
                      A{"fx", &p.fx}, A{"fy", &p.fy}, A{"fz", &p.fz}};
  if (version >= 2)
    for (A r : {A{"wx", &p.wx}, A{"wy", &p.wy}, A{"wz", &p.wz}, A{"tx", &p.tx}, A{"ty", &p.ty}, A{"tz", &p.tz}})
      a.push_back(r);
  a.push_back(A{"body", nullptr, &p.body});
  for (A r : {A{"top_ox", &s.top.ox}, A{"top_oy", &s.top.oy}, A{"top_oz", &s.top.oz}}) a.push_back(r);
  if (version >= 2) {
    a.push_back(A{"history_pair", nullptr, nullptr, &s.history.pair});
    a.push_back(A{"history_xi", &s.history.xi});
  }
  if (s.contact.rolling_on()) a.push_back(A{"history_roll", &s.history.roll});  // a rolling model's psi
  if (ids) a.push_back(A{"ids", nullptr, nullptr, &s.ids});
  if (s.contact.sizes == contact::Sizes::per_particle)  // version 4: each particle's radius and mass
    for (A r : {A{"radius", &p.radius}, A{"mass", &p.mass}}) a.push_back(r);
  if (s.contact.n_materials > 1)  // version 4: each particle's material
    a.push_back(A{"material", nullptr, nullptr, nullptr, &p.material});
  if (!s.walls.empty()) {  // version 4: the walls' contact histories
    a.push_back(A{"wall_history_pair", nullptr, nullptr, &s.wall_history.pair});
    a.push_back(A{"wall_history_xi", &s.wall_history.xi});
    if (s.contact.rolling_on()) a.push_back(A{"wall_history_roll", &s.wall_history.roll});
  }
  return a;
}

// The contact table, every constant (doubles round-trip exactly through JSON).
// The contact model, its sub-models and every constant (doubles round-trip
// exactly through JSON). The sub-models' names were added later: a file
// without them holds hooke, no rolling, and the damping its eta table was
// built with (power where it has a dashpot exponent, else restitution: the
// label only, eta itself is stored).
nlohmann::json contact_table_json(const contact::ContactModel& c) {
  nlohmann::json j = {{"d", c.d}, {"k_n", c.k_n}, {"clamp", c.clamp}, {"dashpot_exponent", c.dashpot_exponent},
                      {"v_ref", c.v_ref}, {"mu", c.tangential.mu}, {"k_t", c.tangential.k_t},
                      {"gamma_t", c.tangential.gamma_t}, {"eta", c.eta}, {"m_eff", c.m_eff}, {"interacts", c.interacts},
                      {"normal", contact::name_of(c.normal)}, {"damping", contact::name_of(c.damping)},
                      {"rolling", contact::name_of(c.rolling)}};
  if (c.rolling_on()) j["roll"] = {{"mu_r", c.roll.mu_r}, {"k_r", c.roll.k_r}, {"gamma_r", c.roll.gamma_r}};
  if (c.sizes == contact::Sizes::per_particle)  // version 4
    j["per_particle"] = {{"reach", c.reach}, {"inv_mass_kind", c.inv_mass_kind}, {"zeta", c.zeta},
                         {"gamma_n", c.gamma_n}};
  if (c.normal == contact::Normal::hertz_material) {  // version 4: the materials and their pairs' constants
    nlohmann::json m = nlohmann::json::array(), pairs = nlohmann::json::array();
    for (int a = 0; a < c.n_materials; ++a) {
      m.push_back({c.materials[std::size_t(a)].E, c.materials[std::size_t(a)].nu});
      for (int b = 0; b < c.n_materials; ++b)
        pairs.push_back({c.material_pairs[std::size_t(a)][std::size_t(b)].k_hertz,
                         c.material_pairs[std::size_t(a)][std::size_t(b)].k_mindlin});
    }
    j["materials"] = {{"E_nu", m}, {"pairs", pairs}, {"tsuji_e", c.tsuji_e}, {"tsuji_alpha", c.tsuji_alpha},
                      {"gamma_t_ratio", c.gamma_t_ratio}, {"mindlin", c.mindlin}};
  }
  return j;
}
contact::ContactModel contact_table_from_json(const nlohmann::json& j) {
  contact::ContactModel c;
  c.d = j.at("d"); c.k_n = j.at("k_n"); c.clamp = j.at("clamp"); c.dashpot_exponent = j.at("dashpot_exponent");
  c.v_ref = j.at("v_ref");
  c.tangential = {j.at("mu"), j.at("k_t"), j.at("gamma_t")};
  j.at("eta").get_to(c.eta); j.at("m_eff").get_to(c.m_eff); j.at("interacts").get_to(c.interacts);
  c.normal = contact::parse_normal(j.value("normal", "hooke"));
  c.damping = contact::parse_damping(j.value("damping", c.dashpot_exponent != 0.0 ? "power" : "restitution"));
  c.rolling = contact::parse_rolling(j.value("rolling", "none"));
  if (c.rolling_on()) c.roll = {j.at("roll").at("mu_r"), j.at("roll").at("k_r"), j.at("roll").at("gamma_r")};
  if (j.contains("per_particle")) {
    const auto& pp = j.at("per_particle");
    c.sizes = contact::Sizes::per_particle;
    c.reach = pp.at("reach");
    pp.at("inv_mass_kind").get_to(c.inv_mass_kind);
    c.zeta = pp.at("zeta");
    c.gamma_n = pp.at("gamma_n");
  }
  if (j.contains("materials")) {
    const auto& mt = j.at("materials");
    const auto& E_nu = mt.at("E_nu");
    c.n_materials = int(E_nu.size());
    if (c.n_materials < 1 || c.n_materials > contact::kMaxMaterials || mt.at("pairs").size() != E_nu.size() * E_nu.size())
      throw std::invalid_argument("materials: 1 to 4, with a constant pair for every two of them");
    for (int a = 0; a < c.n_materials; ++a) {
      c.materials[std::size_t(a)] = {E_nu.at(std::size_t(a)).at(0).get<double>(), E_nu.at(std::size_t(a)).at(1).get<double>()};
      for (int b = 0; b < c.n_materials; ++b) {
        const auto& pr = mt.at("pairs").at(std::size_t(a * c.n_materials + b));
        c.material_pairs[std::size_t(a)][std::size_t(b)] = {pr.at(0).get<double>(), pr.at(1).get<double>()};
      }
    }
    c.tsuji_e = mt.at("tsuji_e");
    c.tsuji_alpha = mt.at("tsuji_alpha");
    c.gamma_t_ratio = mt.at("gamma_t_ratio");
    c.mindlin = mt.at("mindlin");
  }
  c.check();
  return c;
}

nlohmann::json scalars_of(const System& s) {
  const TopPlate& T = s.top;
  nlohmann::json j = {{"Lx", s.box.Lx}, {"Ly", s.box.Ly}, {"n_particles", s.p.size()}, {"n_grains", s.n_grains},
          {"bottom_begin", s.bottom_begin}, {"bottom_end", s.bottom_end},
          {"top", {{"present", T.present}, {"M", T.M}, {"X", T.X}, {"Z", T.Z}, {"VX", T.VX}, {"VZ", T.VZ},
                   {"FX", T.FX}, {"FZ", T.FZ}, {"FX_contact", T.FX_contact}, {"FZ_contact", T.FZ_contact},
                   {"begin", T.begin}, {"end", T.end}}},
          {"m", s.m}, {"pressure_force", s.pressure_force}, {"k_m", s.k_m}, {"V_d", s.V_d}, {"X_end", s.X_end},
          {"t", s.t}, {"step", s.step}, {"t_origin", s.t_origin}, {"step_origin", s.step_origin},
          {"D", s.D}, {"D_normal", s.D_normal}, {"D_tangential", s.D_tangential}, {"D_slide", s.D_slide},
          {"D_rolling", s.D_rolling},
          {"W_drive", s.W_drive}, {"E0", s.E0}, {"n_history", s.history.size()},
          {"last", {{"U_elastic", s.last.U_elastic}, {"P_dissipation", s.last.P_dissipation},
                    {"max_overlap", s.last.max_overlap}, {"n_contacts", s.last.n_contacts},
                    {"U_tangential", s.last.U_tangential}, {"P_tangential", s.last.P_tangential},
                    {"E_slide", s.last.E_slide}, {"n_sliding", s.last.n_sliding}, {"n_near_limit", s.last.n_near_limit},
                    {"U_rolling", s.last.U_rolling}, {"P_rolling", s.last.P_rolling},
                    {"E_slide_rolling", s.last.E_slide_rolling}}}};
  if (s.box.periodic_z()) j["Lz"] = s.box.Lz;  // version 3 (and 4)
  if (!s.walls.empty()) {  // version 4, written only then
    j["walls"] = nlohmann::json::array();
    for (const Wall& w : s.walls) j["walls"].push_back({{"z", w.z}, {"side", w.side}, {"material", w.material}});
    j["n_wall_history"] = s.wall_history.size();
  }
  if (gravity_on(s)) j["gravity"] = {s.gravity[0], s.gravity[1], s.gravity[2]};
  // a box whose periodic ranges do not start at 0 (an imported state's): written only then
  if (s.box.xlo != 0.0 || s.box.ylo != 0.0 || s.box.zlo != 0.0) j["box_lo"] = {s.box.xlo, s.box.ylo, s.box.zlo};
  j["scene"] = scene_name(s.scene);
  j["contact_table"] = contact_table_json(s.contact);
  return j;
}

// The oldest version that holds the state (docs in checkpoint.hpp).
bool needs_version_4(const System& s) {
  return s.contact.sizes == contact::Sizes::per_particle || !s.walls.empty() || gravity_on(s);
}
std::uint32_t version_for(const System& s) {
  if (needs_version_4(s)) return 4u;
  return s.box.periodic_z() ? 3u : 2u;
}

// Version 1 headers lack the friction scalars: they are zero there.
void restore_scalars(System& s, const nlohmann::json& j) {
  TopPlate& T = s.top;
  const auto& t = j.at("top");
  s.box.Lx = j.at("Lx"); s.box.Ly = j.at("Ly"); s.box.Lz = j.value("Lz", 0.0);
  s.walls.clear();
  if (j.contains("walls"))
    for (const auto& w : j.at("walls")) {
      s.walls.push_back(Wall{w.at("z").get<double>(), w.at("side").get<int>(), w.value("material", 0)});
      if (s.walls.back().side != 1 && s.walls.back().side != -1) throw nlohmann::json::other_error::create(501, "a wall's side is +1 or -1", nullptr);
    }
  if (j.contains("gravity")) for (int q = 0; q < 3; ++q) s.gravity[q] = j.at("gravity").at(q).get<double>();
  if (j.contains("box_lo")) { s.box.xlo = j["box_lo"].at(0); s.box.ylo = j["box_lo"].at(1); s.box.zlo = j["box_lo"].at(2); }
  s.n_grains = j.at("n_grains"); s.bottom_begin = j.at("bottom_begin"); s.bottom_end = j.at("bottom_end");
  T.present = t.at("present"); T.M = t.at("M"); T.X = t.at("X"); T.Z = t.at("Z"); T.VX = t.at("VX");
  T.VZ = t.at("VZ"); T.FX = t.at("FX"); T.FZ = t.at("FZ"); T.begin = t.at("begin"); T.end = t.at("end");
  T.FX_contact = t.value("FX_contact", 0.0); T.FZ_contact = t.value("FZ_contact", 0.0);
  s.m = j.at("m"); s.pressure_force = j.at("pressure_force"); s.k_m = j.at("k_m"); s.V_d = j.at("V_d");
  s.X_end = j.at("X_end"); s.t = j.at("t"); s.step = j.at("step"); s.t_origin = j.at("t_origin");
  s.step_origin = j.at("step_origin"); s.D = j.at("D"); s.W_drive = j.at("W_drive"); s.E0 = j.at("E0");
  s.D_normal = j.value("D_normal", s.D); s.D_tangential = j.value("D_tangential", 0.0);
  s.D_slide = j.value("D_slide", 0.0);
  s.D_rolling = j.value("D_rolling", 0.0);
  const auto& l = j.at("last");
  s.last.U_elastic = l.at("U_elastic"); s.last.P_dissipation = l.at("P_dissipation");
  s.last.max_overlap = l.at("max_overlap"); s.last.n_contacts = l.at("n_contacts");
  s.last.U_tangential = l.value("U_tangential", 0.0); s.last.P_tangential = l.value("P_tangential", 0.0);
  s.last.E_slide = l.value("E_slide", 0.0); s.last.n_sliding = l.value("n_sliding", std::size_t(0));
  s.last.n_near_limit = l.value("n_near_limit", std::size_t(0));
  s.last.U_rolling = l.value("U_rolling", 0.0); s.last.P_rolling = l.value("P_rolling", 0.0);
  s.last.E_slide_rolling = l.value("E_slide_rolling", 0.0);
}

[[noreturn]] void refuse(const std::string& source, const std::string& why) {
  throw CheckpointError(source + ": not a usable granref checkpoint: " + why);
}

}  // namespace

std::string checkpoint_bytes(const System& s, const Params& P, const nlohmann::json& protocol) {
  nlohmann::json h;
  h["format"] = "granref checkpoint";
  h["granref_version"] = GRANREF_VERSION;
  h["parameters_toml"] = params_to_toml(P);
  h["system"] = scalars_of(s);
  h["protocol"] = protocol;
  // The dynamics draws no random numbers; the scene's Philox streams are keyed
  // by scene.seed (in the parameters) and were only used to build the scene.
  h["rng"] = {{"generator", "Philox4x64 (Random123)"}, {"key", P.scene.seed}, {"draws_after_build", 0}};
  h["arrays"] = nlohmann::json::array();
  const bool ids = !s.ids.empty();
  if (ids) h["system"]["ids"] = true;
  for (const auto& a : arrays_of(s, kCheckpointVersion, ids))
    h["arrays"].push_back({{"name", a.name}, {"type", a.type()}, {"count", a.count()}});
  const std::string header = h.dump();

  std::string out(kMagic, sizeof kMagic);
  put(out, version_for(s));
  put(out, std::uint64_t(header.size()));
  out += header;
  for (const auto& a : arrays_of(s, kCheckpointVersion, ids))
    if (a.count()) out.append(static_cast<const char*>(a.data()), a.count() * a.element_bytes());
  put(out, std::uint64_t(out.size()));
  put(out, crc32(out.data(), out.size()));
  return out;
}

void write_checkpoint(const std::string& path, const System& s, const Params& P, const nlohmann::json& protocol) {
  write_file_atomic(path, checkpoint_bytes(s, P, protocol));
}

Checkpoint parse_checkpoint(const std::string& b, const std::string& src) {
  const std::size_t fixed = sizeof kMagic + 4 + 8;
  if (b.size() < fixed + 12) refuse(src, fmt::format("only {} bytes (truncated or empty)", b.size()));
  if (std::memcmp(b.data(), kMagic, sizeof kMagic) != 0) refuse(src, "wrong magic bytes (not a checkpoint)");
  std::uint32_t version;
  std::memcpy(&version, b.data() + sizeof kMagic, 4);
  if (version < 1 || version > kCheckpointVersion)
    refuse(src, fmt::format("format version {} (this granref reads versions 1 to {})", version, kCheckpointVersion));
  std::uint64_t total;
  std::memcpy(&total, b.data() + b.size() - 12, 8);
  if (total != b.size() - 12)
    refuse(src, fmt::format("length field says {} bytes of content, file has {} (truncated or appended to)", total,
                            b.size() - 12));
  std::uint32_t crc_stored;
  std::memcpy(&crc_stored, b.data() + b.size() - 4, 4);
  if (crc32(b.data(), b.size() - 4) != crc_stored) refuse(src, "CRC-32 mismatch (corrupted)");
  std::uint64_t hdr_bytes;
  std::memcpy(&hdr_bytes, b.data() + sizeof kMagic + 4, 8);
  if (hdr_bytes > total - fixed) refuse(src, "header length exceeds the file");

  Checkpoint c;
  try {
    c.header = nlohmann::json::parse(b.begin() + fixed, b.begin() + fixed + std::ptrdiff_t(hdr_bytes));
    c.params = parse_stored_case(c.header.at("parameters_toml").get<std::string>(), src + " (stored parameters)");
    System& s = c.system;
    restore_scalars(s, c.header.at("system"));
    // The contact model first: it says which arrays the file holds (a rolling
    // model's histories). A file written before it was recorded holds none:
    // complete_checkpoint (protocol/state.hpp) derives it from the parameters.
    const auto& sys = c.header.at("system");
    c.contact_recorded = sys.contains("contact_table");
    try {
      if (c.contact_recorded) s.contact = contact_table_from_json(sys.at("contact_table"));
    } catch (const std::invalid_argument& e) {
      refuse(src, std::string("contact model: ") + e.what());
    }
    const std::size_t n = c.header.at("system").at("n_particles");
    const std::size_t n_top = s.top.end - s.top.begin;
    const std::size_t n_hist = c.header.at("system").value("n_history", std::size_t(0));
    const std::size_t n_wall_hist = c.header.at("system").value("n_wall_history", std::size_t(0));
    std::size_t at = fixed + hdr_bytes;
    const auto& listed = c.header.at("arrays");
    auto specs = arrays_of(s, version, sys.value("ids", false));
    if (listed.size() != specs.size()) refuse(src, "unexpected list of arrays");
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const auto& a = specs[k];
      const std::size_t count = listed[k].at("count");
      const std::string name = a.name;
      const std::size_t expect = name.rfind("top_", 0) == 0 ? n_top
                                 : name == "ids"          ? n
                                 : name == "history_pair" ? n_hist
                                 : name == "history_xi" || name == "history_roll" ? 3 * n_hist
                                 : name == "wall_history_pair" ? n_wall_hist
                                 : name == "wall_history_xi" || name == "wall_history_roll" ? 3 * n_wall_hist
                                                                                  : n;  // radius, mass too
      if (listed[k].at("name") != a.name || listed[k].at("type") != a.type() || count != expect)
        refuse(src, fmt::format("array '{}' has {} entries, expected {}", a.name, count, expect));
      const std::size_t bytes = count * a.element_bytes();
      if (at + bytes > total) refuse(src, "arrays run past the end of the file");
      if (a.f64) a.f64->resize(count);
      else if (a.u8) a.u8->resize(count);
      else if (a.bytes) a.bytes->resize(count);
      else a.u64->resize(count);
      if (bytes) std::memcpy(a.data(), b.data() + at, bytes);
      if (a.u8)
        for (Body body : *a.u8)
          if (std::uint8_t(body) >= n_body_kinds) refuse(src, "invalid body kind");
      at += bytes;
    }
    if (version < 2) {  // frictionless: no rotation, no torques, no histories
      for (auto* v : {&s.p.wx, &s.p.wy, &s.p.wz, &s.p.tx, &s.p.ty, &s.p.tz}) v->assign(n, 0.0);
      s.history.clear();
    }
    if (at != total) refuse(src, "bytes left over after the arrays");
    if (s.n_grains > n || s.bottom_end > n || s.top.end > n || s.top.begin > s.top.end)
      refuse(src, "particle ranges exceed the particle count");
    for (std::size_t k = 0; k < s.history.size(); ++k) {
      const std::uint64_t key = s.history.pair[k];
      if ((key >> 32) >= (key & 0xffffffffu) || (key & 0xffffffffu) >= n || (k > 0 && s.history.pair[k - 1] >= key))
        refuse(src, "contact history keys are not ascending pairs i < j of particles");
    }
    if (version < 2 && c.params.contact.mu > 0) refuse(src, "a version 1 checkpoint cannot hold friction");
    const bool own = s.contact.sizes == contact::Sizes::per_particle;
    if (needs_version_4(s) != (version >= 4))
      refuse(src, fmt::format("format version {} {} per-particle sizes, walls or gravity (version 4 holds them, "
                              "versions 1 to 3 do not)", version, needs_version_4(s) ? "with" : "without"));
    if (!s.walls.empty() && (!own || s.box.periodic_z()))
      refuse(src, "walls need the state's own sizes and a box open in z");
    for (std::uint8_t mat : s.p.material)
      if (int(mat) >= s.contact.n_materials) refuse(src, "a particle's material is not one of the contact table's");
    for (const Wall& w : s.walls)
      if (s.contact.normal == contact::Normal::hertz_material && w.material >= s.contact.n_materials)
        refuse(src, "a wall's material is not one of the contact table's");
    for (std::size_t k = 0; k < s.wall_history.size(); ++k) {
      const std::uint64_t key = s.wall_history.pair[k];
      if ((key >> 32) >= s.n_grains || (key & 0xffffffffu) >= s.walls.size() ||
          (k > 0 && s.wall_history.pair[k - 1] >= key))
        refuse(src, "wall contact history keys are not ascending (grain, wall) pairs");
    }
    if ((version == 3) != (s.box.periodic_z() && !own) || !std::isfinite(s.box.Lz))
      refuse(src, fmt::format("format version {} with Lz = {} (version 3 holds a periodic z, Lz > 0; versions 1 and 2 "
                              "an open one; version 4 either)", version, s.box.Lz));
    if (own)
      for (std::size_t i = 0; i < n; ++i)
        if (!(s.p.radius[i] > 0.0 && std::isfinite(s.p.radius[i]) && s.p.mass[i] > 0.0 && std::isfinite(s.p.mass[i]) &&
              2.0 * s.p.radius[i] <= s.contact.reach))
          refuse(src, fmt::format("particle {}: radius {} and mass {} must be finite and > 0, the diameter at most "
                                  "the contact table's reach {}", i, s.p.radius[i], s.p.mass[i], s.contact.reach));
    // The scene; files written before it was recorded hold the stick-slip scene.
    try {
      s.scene = parse_scene_kind(sys.value("scene", std::string("stick_slip")));
    } catch (const std::invalid_argument& e) {
      refuse(src, e.what());
    }
    c.protocol = c.header.at("protocol");
  } catch (const nlohmann::json::exception& e) {
    refuse(src, std::string("header: ") + e.what());
  } catch (const CaseError& e) {
    refuse(src, e.what());
  }
  return c;
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open the checkpoint");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_checkpoint(ss.str(), path);
}

std::string first_difference(const System& a, const System& b) {
  const std::string sa = scalars_of(a).dump(), sb = scalars_of(b).dump();
  if (sa != sb) return "scalars differ: " + sa + " vs " + sb;
  if (a.ids != b.ids) return "particle ids differ";
  auto A = arrays_of(a), B = arrays_of(b);
  for (std::size_t k = 0; k < A.size(); ++k) {
    const bool same = A[k].count() == B[k].count() &&
                      (A[k].count() == 0 ||
                       std::memcmp(A[k].data(), B[k].data(), A[k].count() * A[k].element_bytes()) == 0);
    if (!same) return std::string("array '") + A[k].name + "' differs";
  }
  return "";
}

}  // namespace granref
