#include "cases/app/key_probes.h"

#include "cases/input/outputs_spec.h"
#include "core/laws.h"

namespace sb::cases {

namespace {

// The biaxial root: a random specimen sized by diameters, the default law
// and sections; every key left out reads its default. Sizes are small and
// valid (the probes are checked, never run).
const char* kRandomDiameters = R"([specimen]
kind = "random"
count = 100
width = 0.01
height = 0.02
diameter_min = 1e-3
diameter_max = 1.5e-3
)";

const char* kRandomGrading = R"([specimen]
kind = "random"
count = 100
width = 0.01
height = 0.02
grading_d = [1e-3, 1.5e-3]
grading_pass = [0.0, 1.0]
)";

const char* kHex = R"([specimen]
kind = "hex"
)";

std::string biaxial(const std::string& specimen, const std::string& law = "", const std::string& more = "") {
  std::string t = "[case]\nname = \"probe\"\nkind = \"biaxial\"\n\n" + specimen + "\n[contact]\nkn = 1e8\nks = 1e8\n";
  if (!law.empty()) t += "law = \"" + law + "\"\n";
  return t + "\n[shear]\ninertial_number = 1e-3\n\n" + more;
}

std::string compression(const std::string& law = "") {
  std::string t = R"([case]
name = "probe"
kind = "compression"

[sample]
count = 50
width = 0.02
height = 0.02
diameter_min = 1e-3
diameter_max = 1.5e-3

[compression]
strain_rate = 1.0
final_strain = 0.1

[contact]
kn = 1e7
ks = 1e7
)";
  return law.empty() ? t : t + "law = \"" + law + "\"\n";
}

// [figures] with a fixed range for every field that takes one (each is
// read only where [figures.range] names it).
std::string figures_section() {
  std::string t = "[figures]\n\n[figures.range]\n";
  for (const auto& f : particle_field_names()) t += f + " = [0, 1]\n";
  return t + "dissipation = [0, 1]\n";
}

std::vector<KeyProbe> make_probes() {
  std::vector<KeyProbe> p;
  p.push_back({"case.kind = \"biaxial\"", -1, biaxial(kRandomDiameters)});
  p.push_back({"case.kind = \"compression\"", -1, compression()});
  // Every law under both kinds: a law's keys depend on the law alone.
  for (const auto& law : law_names())
    if (law != "linear") {
      p.push_back({"contact.law = \"" + law + "\"", 0, biaxial(kRandomDiameters, law)});
      p.push_back({"contact.law = \"" + law + "\"", 1, compression(law)});
    }
  p.push_back({"specimen.grading_d given", 0, biaxial(kRandomGrading)});
  const int hex = static_cast<int>(p.size());
  p.push_back({"specimen.kind = \"hex\"", 0, biaxial(kHex)});
  const int region = static_cast<int>(p.size());
  p.push_back({"[[specimen.imperfection]] given", hex,
               biaxial(std::string(kHex) + "\n[[specimen.imperfection]]\ncentre = [0.25, 0.4]\nradius = 0.05\n")});
  p.push_back({"specimen.imperfection[].polygon given", region,
               biaxial(std::string(kHex) + "\n[[specimen.imperfection]]\npolygon = [0.2, 0.3, 0.3, 0.3, 0.3, 0.4]\n")});
  p.push_back({"[fields] given", 0, biaxial(kRandomDiameters, "", "[fields]\n")});
  p.push_back({"[figures] given", 0, biaxial(kRandomDiameters, "", figures_section())});
  return p;
}

}  // namespace

const std::vector<KeyProbe>& key_probes() {
  static const std::vector<KeyProbe> p = make_probes();
  return p;
}

}  // namespace sb::cases
