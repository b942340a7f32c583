#include "cases/input/case_common.h"

#include <algorithm>

namespace sb::cases {

CaseInfo read_case_info(CaseReader& r, const std::vector<std::string>& kinds) {
  CaseInfo c;
  if (!r.has("case.name")) r.fail("case.name", "required: a short name for the case");
  c.name = r.text("case.name");
  if (c.name.empty()) r.fail("case.name", "required: a short name for the case");
  c.kind = r.choice("case.kind", kinds.front(), kinds);
  c.description = r.text("case.description", "");
  c.seed = static_cast<std::uint64_t>(r.integer("case.seed", 1, 0, INT64_MAX, "random seed"));
  r.accept_table("case.notes");  // free-form notes, echoed only
  r.accept_table("case.reference");  // reference numbers kept beside the case
  return c;
}

WorldSettings read_world(CaseReader& r) {
  WorldSettings w;
  w.thickness = r.number("world.thickness", 1.0, Range::positive(), "m");
  w.gravity = r.vec2("world.gravity", Vec2(0.0, 0.0), "m/s^2");
  w.local_damping = r.number("world.local_damping", 0.0, Range::unit_open(), "PFC2D alpha");
  w.dt = r.number("world.dt", 0.0, Range::non_negative(), "s, 0 = automatic");
  w.dt_safety = r.number("world.dt_safety", 0.5, {0.0, 1.0, true, false}, "of the critical step");
  w.skin_ratio = r.number("world.skin_ratio", 0.2, Range::positive(), "of the smallest radius");
  w.max_overlap_ratio = r.number("world.max_overlap_ratio", 0.5, Range::positive(), "of the smaller radius");
  // Off: dashpots the springs' step cannot carry shorten the step (the
  // explicit reference); on: the step stays the springs' and those bodies'
  // inertia is raised (core/world.h, README.md "Dashpots and the time step").
  w.scale_damped_inertia = r.boolean("world.scale_damped_inertia", false);
  // On: the rolling moment's absolute dashpot (contact.c_theta, contact.
  // rolling_viscosity) is integrated implicitly and the step stays the
  // springs' (core/world_dashpots.cpp).
  w.implicit_dashpots = r.boolean("world.implicit_dashpots", false);
  return w;
}

namespace {

Range range_of(const KeyRange& k) {
  return {std::max(k.lo, -1e300), std::min(k.hi, 1e300), k.lo_open, k.hi_open};
}

// What an error message puts in brackets after the range.
template <class K>
std::string unit_of(const K& k) {
  return std::string(k.unit) == "-" ? "dimensionless" : std::string(k.unit);
}

// A key that takes a number or a word (rolling_stiffness = "bardet_huang"):
// the reference says so, since the reading call sees one of them. fallback:
// "word" when the word is the default, "" to keep the number's.
void note_word_key(CaseReader& r, const std::string& key, const char* word, const std::string& fallback, Range range,
                   const std::string& unit) {
  std::string quoted = "\"";  // (not "\"" + std::string(word): g++ 12 warns falsely, -Wstringop-overflow)
  quoted.append(word).append("\"");
  r.document(key,
             {"number or " + quoted, fallback == "word" ? quoted : fallback, range.interval() + " or " + quoted, unit});
}

// One part's keys (core/law_keys.h) under table `sec`; a missing key keeps
// the value `p` holds (the part's fallback, or that of the table `base`
// it inherits from; "" for none).
template <class Part>
void read_part(CaseReader& r, const std::string& sec, typename Part::Params& p, const std::string& base) {
  const bool inherited = !base.empty();
  const std::string from_base = "[" + base + "]'s";  // the key reference's default of an inherited key
  for (const auto& k : Part::kNumbers) {
    const std::string key = sec + "." + k.name;
    if (k.word) {
      const std::string fallback = inherited ? from_base : p.*k.word_flag ? "word" : "";
      note_word_key(r, key, k.word, fallback, range_of(k.range), unit_of(k));
    } else if (inherited) {
      r.document(key, {"", from_base, "", ""});
    }
    if (k.word && r.has(key) && r.table().at_path(key).node()->is_string()) {
      r.choice(key, k.word, {k.word});
      p.*k.word_flag = true;
      continue;
    }
    if (k.required && !inherited) {
      p.*k.member = r.number(key, range_of(k.range), unit_of(k));
    } else {
      const bool given = r.has(key);
      p.*k.member = r.number(key, p.*k.member, range_of(k.range), unit_of(k));
      if (k.word && given) p.*k.word_flag = false;
    }
  }
  for (const auto& k : Part::kSwitches) {
    p.*k.member = r.boolean(sec + "." + k.name, p.*k.member);
    if (inherited) r.document(sec + "." + k.name, {"", from_base, "", ""});
  }
}

// The part's own fallbacks (a table that inherits nothing).
template <class Part>
typename Part::Params fallbacks() {
  typename Part::Params p{};
  for (const auto& k : Part::kNumbers) p.*k.member = k.fallback;
  for (const auto& k : Part::kSwitches) p.*k.member = k.fallback;
  return p;
}

// `base`: the values of the table [contact] that `sec` inherits from (null: none).
template <class Law>
typename Law::Params read_pair(CaseReader& r, const std::string& sec, const typename Law::Params* base) {
  typename Law::Params p;
  if (base) {
    p = *base;
  } else {
    p.normal = fallbacks<typename Law::NormalPart>();
    p.tangential = fallbacks<typename Law::TangentialPart>();
    p.rolling = fallbacks<typename Law::RollingPart>();
  }
  const std::string from = base ? "contact" : "";
  read_part<typename Law::NormalPart>(r, sec, p.normal, from);
  read_part<typename Law::TangentialPart>(r, sec, p.tangential, from);
  read_part<typename Law::RollingPart>(r, sec, p.rolling, from);
  return p;
}

template <class Law>
LawTable<Law> read_table(CaseReader& r, const std::string& rule) {
  using Params = typename Law::Params;
  const Params grain = read_pair<Law>(r, "contact", nullptr);
  const Params wall = read_pair<Law>(r, "contact.wall", &grain);
  Params smooth = grain;
  smooth.tangential.mu = 0.0;  // side walls are frictionless unless [contact.side_wall] says otherwise
  const Params side = read_pair<Law>(r, "contact.side_wall", &smooth);
  r.document("contact.side_wall.friction", {"", "0", "", ""});
  const Params membrane = read_pair<Law>(r, "contact.membrane", &grain);
  auto pair_of = [&](const Params& a, const Params& own) {
    Params p = own;
    if (rule == "series") {
      p.normal.kn = series_stiffness(a.normal.kn, own.normal.kn);
      p.tangential.ks =
          own.tangential.ks > 0.0 && a.tangential.ks > 0.0 ? series_stiffness(a.tangential.ks, own.tangential.ks) : 0.0;
    }
    Law::complete(p);
    return p;
  };
  LawTable<Law> t(kMaterialCount, pair_of(grain, grain));
  t.set(kGrain, kGrain, pair_of(grain, grain));
  t.set(kGrain, kWall, pair_of(grain, wall));
  t.set(kGrain, kMembrane, pair_of(grain, membrane));
  t.set(kMembrane, kMembrane, pair_of(membrane, membrane));
  t.set(kMembrane, kWall, pair_of(membrane, wall));
  t.set(kWall, kWall, pair_of(wall, wall));
  t.set(kGrain, kSideWall, pair_of(grain, side));
  t.set(kMembrane, kSideWall, pair_of(membrane, side));
  t.set(kWall, kSideWall, pair_of(wall, side));
  t.set(kSideWall, kSideWall, pair_of(side, side));
  return t;
}

}  // namespace

AnyLawTable read_contact(CaseReader& r) {
  const std::string law = r.choice("contact.law", "linear", law_names());
  const std::string rule = r.choice("contact.stiffness", "direct", {"direct", "series"});
  AnyLawTable table;
  with_law_named(law, [&]<class Law>() { table = read_table<Law>(r, rule); });
  return table;
}

OutputSpec read_output(CaseReader& r) {
  OutputSpec o;
  o.record_every = r.integer("output.record_every", 1000, 1, INT64_MAX, "steps between series rows");
  o.progress_every = r.number("output.progress_every", 2.0, Range::positive(), "s");
  return o;
}

}  // namespace sb::cases
