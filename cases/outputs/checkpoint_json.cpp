#include "cases/outputs/checkpoint_json.h"

#include <stdexcept>

namespace sb::cases::checkpoint {

nlohmann::json of(const Vec2& v) { return {v.x(), v.y()}; }
Vec2 vec2(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

nlohmann::json of(const std::vector<Vec2>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (const Vec2& x : v) j.push_back(of(x));
  return j;
}
std::vector<Vec2> vec2s(const nlohmann::json& j) {
  std::vector<Vec2> v;
  v.reserve(j.size());
  for (const auto& x : j) v.push_back(vec2(x));
  return v;
}

// A contact as one array: a, b, point, normal, overlap, fn, ft, m, sliding, branch.
nlohmann::json of(const Snapshot& s) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactRecord& c : s.contacts)
    contacts.push_back({c.a, c.b, c.point.x(), c.point.y(), c.normal.x(), c.normal.y(), c.overlap, c.fn, c.ft, c.m,
                        c.sliding, c.branch.x(), c.branch.y()});
  return {{"pos", of(s.pos)},
          {"angle", s.angle},
          {"radius", s.radius},
          {"shape_body", s.shape_body},
          {"shape_radius", s.shape_radius},
          {"contacts", contacts},
          {"axial_strain", s.axial_strain},
          {"time", s.time},
          {"thickness", s.thickness}};
}

Snapshot snapshot(const nlohmann::json& j) {
  Snapshot s;
  s.pos = vec2s(j.at("pos"));
  s.angle = j.at("angle").get<std::vector<double>>();
  s.radius = j.at("radius").get<std::vector<double>>();
  s.shape_body = j.at("shape_body").get<std::vector<Index>>();
  s.shape_radius = j.at("shape_radius").get<std::vector<double>>();
  for (const auto& c : j.at("contacts")) {
    ContactRecord r;
    r.a = c.at(0).get<Index>();
    r.b = c.at(1).get<Index>();
    r.point = Vec2(c.at(2).get<double>(), c.at(3).get<double>());
    r.normal = Vec2(c.at(4).get<double>(), c.at(5).get<double>());
    r.overlap = c.at(6).get<double>();
    r.fn = c.at(7).get<double>();
    r.ft = c.at(8).get<double>();
    r.m = c.at(9).get<double>();
    r.sliding = c.at(10).get<bool>();
    r.branch = Vec2(c.at(11).get<double>(), c.at(12).get<double>());
    s.contacts.push_back(r);
  }
  s.axial_strain = j.at("axial_strain").get<double>();
  s.time = j.at("time").get<double>();
  s.thickness = j.at("thickness").get<double>();
  const std::size_t nb = s.pos.size();
  if (s.angle.size() != nb || s.radius.size() != nb || s.shape_body.size() != s.shape_radius.size())
    throw std::invalid_argument("a snapshot's arrays differ in length");
  return s;
}

nlohmann::json of(const StressState& s) {
  return {s.sigma(0, 0), s.sigma(0, 1), s.sigma(1, 0), s.sigma(1, 1), s.sigma1, s.sigma3, s.theta1, s.p, s.q, s.stress_ratio};
}
StressState stress(const nlohmann::json& j) {
  StressState s;
  s.sigma << j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(), j.at(3).get<double>();
  s.sigma1 = j.at(4).get<double>();
  s.sigma3 = j.at(5).get<double>();
  s.theta1 = j.at(6).get<double>();
  s.p = j.at(7).get<double>();
  s.q = j.at(8).get<double>();
  s.stress_ratio = j.at(9).get<double>();
  return s;
}

nlohmann::json of(const EnergyLedger& e) {
  return {e.W_boundary, e.W_body, e.E_strain, e.E_kinetic, e.D_slip, e.D_roll, e.D_damp, e.D_visc, e.E_0, e.steps};
}
EnergyLedger ledger(const nlohmann::json& j) {
  EnergyLedger e;
  double* d[] = {&e.W_boundary, &e.W_body, &e.E_strain, &e.E_kinetic, &e.D_slip, &e.D_roll, &e.D_damp, &e.D_visc, &e.E_0};
  for (std::size_t k = 0; k < std::size(d); ++k) *d[k] = j.at(k).get<double>();
  e.steps = j.at(std::size(d)).get<long long>();
  return e;
}

nlohmann::json of(const DissipationMap& m) {
  return {{"origin", of(m.origin())}, {"pixel", m.pixel()}, {"nx", m.nx()}, {"ny", m.ny()},
          {"values", std::vector<double>(m.values().begin(), m.values().end())}, {"outside", m.outside()}};
}
DissipationMap dissipation_map(const nlohmann::json& j) {
  DissipationMap m(vec2(j.at("origin")), j.at("pixel").get<double>(), j.at("nx").get<int>(), j.at("ny").get<int>());
  if (!m.assign(j.at("values").get<std::vector<double>>(), j.at("outside").get<double>()))
    throw std::invalid_argument("a dissipation map's values do not fill its grid");
  return m;
}

nlohmann::json of(const PolarAccumulator& p) { return std::vector<double>(p.sums().begin(), p.sums().end()); }
PolarAccumulator polar(const nlohmann::json& j) {
  const auto sums = j.get<std::vector<double>>();
  PolarAccumulator p(static_cast<int>(sums.size()));
  p.assign(sums);
  return p;
}

}  // namespace sb::cases::checkpoint
