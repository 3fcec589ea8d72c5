#include "granref/observe/metadata.hpp"

#include <string>

#include "granref/contact/spring_dashpot.hpp"

namespace granref {

nlohmann::json derived_json(const System& s, const Params& P) {
  nlohmann::json j;
  const auto& t = s.contact;
  j["zeta"] = contact::damping_ratio(P.contact.e);
  for (int a = 0; a < n_body_kinds; ++a)
    for (int b = a; b < n_body_kinds; ++b) {
      if (!t.interacts[a][b]) continue;
      const std::string key = std::string(body_name(Body(a))) + "-" + body_name(Body(b));
      j["contacts"][key] = {{"m_eff", t.m_eff[a][b]},
                            {"eta", t.eta[a][b]},
                            {"t_c", contact::contact_time(t.k_n, t.eta[a][b], t.m_eff[a][b])},
                            {"e_clamped", contact::restitution_clamped(t.k_n, t.eta[a][b], t.m_eff[a][b])}};
    }
  j["n_grains"] = s.n_grains;
  j["n_bottom_plate"] = s.bottom_end - s.bottom_begin;
  j["n_top_plate"] = s.top.end - s.top.begin;
  j["pressure_force"] = s.pressure_force;
  return j;
}

}  // namespace granref
