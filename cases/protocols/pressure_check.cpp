#include "cases/protocols/pressure_check.h"

#include <sstream>
#include <utility>
#include <vector>

namespace sb::cases {

double pressure_overlap_ratio(double pressure, double thickness, double kn) { return 2.0 * pressure * thickness / kn; }

void check_pressure_carried(const CaseReader& r, const BiaxialCase& c) {
  struct Carrier {
    Material other;   // the grain's partner
    const char* name;  // as the message names the contact
    const char* key;   // the case file key of its stiffness
  };
  std::vector<Carrier> carriers = {{kGrain, "grain-grain", "contact.kn"}, {kWall, "grain-platen", "contact.wall.kn"}};
  if (c.lateral == Lateral::kWalls) carriers.push_back({kSideWall, "grain-side wall", "contact.side_wall.kn"});
  // Membrane discs are loaded over their own diameter: the same ratio, of
  // their radius.
  if (c.lateral == Lateral::kMembrane) carriers.push_back({kMembrane, "grain-membrane", "contact.membrane.kn"});
  const double limit = c.world.max_overlap_ratio;  // -
  for (const Carrier& k : carriers) {
    const double kn = std::visit([&](const auto& t) { return t.at(kGrain, k.other).normal.kn; }, c.law);  // N/m
    const double ratio = pressure_overlap_ratio(c.pressure, c.world.thickness, kn);
    if (ratio > limit) {
      std::ostringstream s;
      s << "the " << k.name << " contacts cannot carry this pressure: a contact carrying it over one grain "
        << "overlaps by pressure x diameter x thickness / k_n = 2 p t / k_n = " << ratio << " of the grain radius"
        << " (p = " << c.pressure << " Pa, t = " << c.world.thickness << " m, k_n = " << kn
        << " N/m; a run stops at world.max_overlap_ratio = " << limit << "): stiffer contacts (" << k.key
        << ") or a lower pressure";
      r.fail("boundary.pressure", s.str());
    }
  }
}

}  // namespace sb::cases
