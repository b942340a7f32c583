// BiaxialOutputs: when fields are written, what is accumulated, the extra
// series columns. What a field file holds: outputs_fields.h; figures:
// outputs_figures.h; the case keys: outputs_spec.h.
//
// Timeline (biaxial_run.cpp::shear):
//   begin    the reference state (start of shearing): positions, angles and
//            the contacts recorded at that step; the strain-field
//            neighbours are fixed here. The dissipation accumulators are
//            attached; they count every tracked step after this one except
//            the first (which opens the energy ledger's interval: the
//            ledger counts nothing in it, and neither do they), so at any
//            state the map's total equals the ledger's D_slip + D_roll.
//   record   every record: the extra columns; a requested strain (or a
//            multiple of fields.every_strain) passed writes the state's
//            fields now; a new largest q keeps the state (snapshot,
//            velocities, bonds and accumulator copies) in memory.
//   finish   the peak and end states are written, energy ratios from
//            series.csv (committed before finish), figures.json and the
//            figures, the VTK files (output.vtk) from the saved fields, and
//            summary["outputs"].
#include "cases/outputs/biaxial_outputs.h"

#include "analysis/contact_stats.h"
#include "analysis/dissipation_binning.h"
#include "analysis/effective_strain.h"
#include "analysis/fabric.h"
#include "cases/input/outputs_spec.h"
#include "cases/outputs/checkpoint_json.h"
#include "cases/outputs/output.h"
#include "cases/outputs/outputs_bands.h"
#include "cases/outputs/outputs_fields.h"
#include "cases/outputs/outputs_figures.h"
#include "cases/outputs/outputs_vtk.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

double or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

std::shared_ptr<const OutputsSpec> default_outputs_spec() { return std::make_shared<OutputsSpec>(); }

}  // namespace

struct BiaxialOutputs::Impl {
  std::shared_ptr<const OutputsSpec> spec;
  fs::path out;
  CaseInfo info;
  World* world = nullptr;  // while the observer is attached

  std::vector<Index> grains;
  std::vector<std::uint8_t> is_grain;  // per body
  std::unique_ptr<bool[]> include;     // per body, for coordination()
  double friction = 0.0;
  double grain_diameter = 0.0;       // m, median over the grains at the reference state
  std::vector<Circle> regions;   // imperfections
  Snapshot ref;
  std::vector<Vec2> shape_offset;
  std::vector<BodyPair> neighbours;
  std::optional<DissipationMap> map;
  std::optional<PolarAccumulator> polar;
  DissipationBinning binning;  // fills map and polar from the world's dissipation observer

  std::size_t next_strain = 0;
  std::int64_t next_every = 0;  // the next multiple of fields.every_strain to write
  double best_q = -1e300, last_q = 0.0;
  std::optional<SavedState> peak;
  std::optional<Snapshot> prev;  // statistics: the previous record, grain-grain contacts only
  std::vector<StateInfo> states;
  nlohmann::json state_numbers = nlohmann::json::object();

  ~Impl() { detach(); }
  // include: is_grain as the bools coordination() takes.
  void set_include() {
    include.reset(new bool[is_grain.size()]);
    for (std::size_t k = 0; k < is_grain.size(); ++k) include[k] = is_grain[k] != 0;
  }
  // The accumulators' observer on the world.
  void attach(World& w) {
    world = &w;
    World* wp = &w;
    Impl* im = this;
    w.set_dissipation_observer([im, wp](const std::vector<ContactDissipation>& d) {
      if (wp->step_work().first) return;  // the ledger's first step counts nothing (energy_ledger.h)
      // 001 §4.3-4.4: sliding and rolling work, on the world's threads.
      im->binning.add(d, im->map ? &*im->map : nullptr, im->polar ? &*im->polar : nullptr, wp->settings().threads);
    });
    // The observer is called only while work is tracked; the runner
    // tracks it when output.energy is on, this makes sure of it (and
    // leaves it on).
    w.track_work(true);
  }
  // The localisation index is recorded where the effective strain is written.
  bool localises() const { return spec->writes_states() && spec->has_field("effective_strain"); }
  void detach() {
    if (world) world->set_dissipation_observer(nullptr);
    world = nullptr;
  }

  FieldContext context() const {
    FieldContext c;
    c.spec = spec.get();
    c.ref = &ref;
    c.grains = grains;
    c.is_grain = is_grain;
    c.shape_offset = shape_offset;
    c.neighbours = neighbours;
    c.friction = friction;
    c.grain_diameter = grain_diameter;
    c.regions = regions;
    return c;
  }

  SavedState save(const World& w, double axial, double q) const {
    SavedState s = saved_state_of(w, axial);
    s.q = q;
    s.map = map;
    s.polar = polar;
    return s;
  }

  // frame: a state of the fields.every_strain schedule only (no per-state
  // figures: a movie's frames, outputs_figures.h).
  void write(const std::string& tag, const SavedState& s, bool frame = false) {
    nlohmann::json j = write_state(out, tag, context(), s);
    j["axial_strain"] = s.snap.axial_strain;
    j["step"] = s.step;
    j["q"] = s.q;
    state_numbers[tag] = j;
    states.push_back({tag, s.snap.axial_strain, s.step, s.q, s.polar && s.polar->total() > 0.0,
                      j.contains("bands") ? j["bands"] : nlohmann::json(), frame});
  }
  StateInfo* written(const std::string& tag) {
    for (StateInfo& s : states)
      if (s.tag == tag) return &s;
    return nullptr;
  }
};

BiaxialOutputs::BiaxialOutputs(std::shared_ptr<const OutputsSpec> spec, fs::path out, const CaseInfo& info)
    : impl_(std::make_unique<Impl>()) {
  impl_->spec = spec ? std::move(spec) : default_outputs_spec();
  impl_->out = std::move(out);
  impl_->info = info;
}

BiaxialOutputs::~BiaxialOutputs() = default;

void BiaxialOutputs::begin(World& world, const std::vector<Index>& grains, double friction,
                           std::vector<Circle> regions) {
  Impl& m = *impl_;
  const OutputsSpec& spec = *m.spec;
  m.grains = grains;
  m.friction = friction;
  m.regions = std::move(regions);
  const auto nb = static_cast<std::size_t>(world.bodies().size());
  m.is_grain.assign(nb, 0);
  for (Index b : grains) m.is_grain[static_cast<std::size_t>(b)] = 1;
  m.set_include();
  if (!spec.writes_states()) return;
  m.ref = make_snapshot(world, 0.0);
  m.shape_offset = world.shapes().offset;
  {
    std::vector<double> d;
    d.reserve(grains.size());
    for (Index b : grains) d.push_back(2.0 * body_radius(m.ref, b));
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
      m.grain_diameter = d[d.size() / 2];
    }
  }
  // Strain-field neighbours at the reference state, grains only (003
  // appendix: in contact at t1; or within a radius).
  if (spec.neighbour_radius > 0.0) {
    std::vector<Vec2> pos;
    for (Index b : grains) pos.push_back(m.ref.pos[static_cast<std::size_t>(b)]);
    for (const BodyPair& p : pairs_within(pos, spec.neighbour_radius))
      m.neighbours.push_back({grains[static_cast<std::size_t>(p.i)], grains[static_cast<std::size_t>(p.j)]});
  } else {
    for (const BodyPair& p : contact_pairs(m.ref))
      if (m.is_grain[static_cast<std::size_t>(p.i)] && m.is_grain[static_cast<std::size_t>(p.j)]) m.neighbours.push_back(p);
  }
  write_geometry(m.out, "start", m.context(), saved_state_of(world, 0.0));

  if (spec.has_field("dissipation") || spec.has_field("polar_dissipation")) {
    // The grid covers the grains at the start, 25% of the width more on
    // each side (bulging) and a pixel above and below; contact points
    // outside it are kept in outside() (dissipation_map.h).
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    const Shapes& sh = world.shapes();
    for (Index s = 0; s < sh.size(); ++s) {
      const auto k = static_cast<std::size_t>(s);
      if (!m.is_grain[static_cast<std::size_t>(sh.body[k])]) continue;
      x0 = std::min(x0, sh.world_pos[k].x() - sh.radius[k]);
      x1 = std::max(x1, sh.world_pos[k].x() + sh.radius[k]);
      y0 = std::min(y0, sh.world_pos[k].y() - sh.radius[k]);
      y1 = std::max(y1, sh.world_pos[k].y() + sh.radius[k]);
    }
    const double h = spec.pixel, w = x1 - x0;
    const Vec2 origin(x0 - 0.25 * w, y0 - h);
    const int nx = static_cast<int>(std::ceil(1.5 * w / h));
    const int ny = static_cast<int>(std::ceil((y1 - y0) / h)) + 2;
    if (spec.has_field("dissipation")) m.map.emplace(origin, h, nx, ny);
    if (spec.has_field("polar_dissipation")) m.polar.emplace(spec.sectors);
    m.attach(world);
  }
}

std::vector<std::string> BiaxialOutputs::columns() const {
  std::vector<std::string> c;
  if (impl_->spec->anisotropy) c.insert(c.end(), {"a_c", "a_n", "a_t", "stress_ratio_sff"});
  if (impl_->spec->statistics)
    c.insert(c.end(),
             {"z_mech", "sliding_fraction", "mobilisation_mean", "n_rolling", "n_sliding", "rolling_sliding_ratio"});
  if (impl_->localises()) c.push_back("localisation_index");
  return c;
}

std::vector<double> BiaxialOutputs::record(const World& world, double axial_strain, double q, double) {
  Impl& m = *impl_;
  const OutputsSpec& spec = *m.spec;
  std::vector<double> v;
  if (spec.anisotropy || spec.statistics) {
    const auto gg = grain_contacts(world.recorded_contacts(), world.shapes().body, m.is_grain);
    if (spec.anisotropy) {
      // 004 Eq. 2 in 2D (fabric.h); 0 where undefined (no grain-grain
      // contact; a_n, a_t when a_c >= 1), and then stress_ratio_sff = 0 too.
      const Anisotropy an = anisotropy(gg);
      const double sff = an.stress_ratio_sff();
      const bool ok = std::isfinite(sff);
      v.insert(v.end(), {or_zero(an.a_c), ok ? an.a_n : 0.0, ok ? an.a_t : 0.0, ok ? sff : 0.0});
    }
    if (spec.statistics) {
      Snapshot snap = make_snapshot(world, axial_strain);
      // Mechanical coordination over the grains, membrane and wall
      // contacts as supports (contact_stats.h).
      const Coordination z = coordination(snap, std::span<const bool>(m.include.get(), snap.pos.size()));
      snap.contacts = gg;
      double im = 0.0;  // mean I_m = |T|/(mu N) (001 Eq. 9); 0 without contacts or friction
      if (m.friction > 0.0) {
        const auto all = mobilisation(snap, m.friction);
        for (double x : all) im += x / static_cast<double>(all.size());
      }
      // 000's arcs over the interval since the previous record, for the
      // contacts that existed then (pair-line frame, contact_stats.h).
      RollSlideCounts n;
      if (m.prev) n = count_modes(contact_arcs(*m.prev, snap));
      const double ns = static_cast<double>(n.sliding_total()), nr = static_cast<double>(n.rolling_total());
      v.insert(v.end(), {or_zero(z.z_mech), or_zero(sliding_fraction(snap)), or_zero(im), nr, ns,
                         ns > 0.0 ? nr / ns : 0.0});
      m.prev = std::move(snap);
    }
  }
  if (m.localises()) {
    // The share of the effective strain since the start of shearing carried
    // by the top 10% of grains (outputs_bands.h); 0 before any grain strains.
    const auto g = effective_strain(m.ref.pos, world.bodies().pos, m.neighbours);
    std::vector<double> gv;
    gv.reserve(m.grains.size());
    for (Index b : m.grains) gv.push_back(g[static_cast<std::size_t>(b)]);
    v.push_back(or_zero(localisation_index(gv, kLocalisationFraction)));
  }
  m.last_q = q;
  if (!spec.writes_states()) return v;
  const bool new_peak = q > m.best_q;  // as the runner finds its peak (strictly larger)
  if (new_peak) m.best_q = q;
  const bool strain = m.next_strain < spec.strains.size() && axial_strain >= spec.strains[m.next_strain];
  // fields.every_strain: every multiple k * every_strain passed (k = 0, 1, ...).
  auto every_due = [&] {
    return spec.every_strain > 0.0 && axial_strain >= static_cast<double>(m.next_every) * spec.every_strain;
  };
  if ((new_peak && spec.peak) || strain || every_due()) {
    SavedState s = m.save(world, axial_strain, q);
    while (m.next_strain < spec.strains.size() && axial_strain >= spec.strains[m.next_strain]) {
      const std::string tag = strain_tag(spec.strains[m.next_strain++]);
      if (StateInfo* w = m.written(tag))
        w->frame = false;  // a requested strain the schedule wrote first: it gets its figures
      else
        m.write(tag, s);
    }
    // A multiple whose tag a requested strain (or a multiple rounding to the
    // same 4 decimals) already wrote is not written twice.
    while (every_due()) {
      const std::string tag = strain_tag(static_cast<double>(m.next_every++) * spec.every_strain);
      if (!m.written(tag)) m.write(tag, s, true);
    }
    if (new_peak && spec.peak) m.peak = std::move(s);
  }
  return v;
}

void BiaxialOutputs::finish(const World& world, double axial_strain, nlohmann::json& summary) {
  Impl& m = *impl_;
  const OutputsSpec& spec = *m.spec;
  m.detach();
  nlohmann::json o;
  if (spec.writes_states()) {
    if (spec.peak && m.peak) m.write("peak", *m.peak);
    if (spec.end) m.write("end", m.save(world, axial_strain, m.last_q));
    nlohmann::json missed = nlohmann::json::array();
    for (std::size_t k = m.next_strain; k < spec.strains.size(); ++k) missed.push_back(spec.strains[k]);
    if (!missed.empty()) o["strains_not_reached"] = missed;
    o["states"] = m.state_numbers;
    o["neighbours"] = spec.neighbour_radius > 0.0 ? nlohmann::json(spec.neighbour_radius) : nlohmann::json("contacts");
    if (m.map || m.polar)
      o["dissipation_interval"] = "every shearing step after the first (the energy ledger's interval) up to each state";
    o["grain_friction"] = m.friction;  // I_m of the VTK contacts (outputs_vtk.h)
  }
  nlohmann::json grid;
  if (m.map) grid = {{"x0", m.map->origin().x()}, {"y0", m.map->origin().y()}, {"pixel", m.map->pixel()},
                     {"nx", m.map->nx()}, {"ny", m.map->ny()}};
  if (!grid.is_null()) o["dissipation_grid"] = grid;
  bool ratios = false;
  if (spec.has_field("energy_ratios")) {
    const nlohmann::json er = write_energy_ratios(m.out, spec.energy_increment);
    ratios = !er.is_null();
    o["energy_ratios"] = ratios ? er : nlohmann::json("not written: series.csv has no energy columns or too few rows");
  }
  if (!spec.figures.empty()) {
    const nlohmann::json manifest = figure_manifest(spec, m.info, m.states, grid, ratios);
    write_json(m.out / "figures.json", manifest);
    if (!have_renderer()) {
      o["figures_skipped"] = "this build has no renderer (SHEARBAND_RENDER off); figures.json lists them";
    } else {
      // A figure that fails does not lose the run: the error is reported
      // and `shearband render <out>` can draw them again.
      try {
        o["figures"] = draw_figures(m.out, manifest);
      } catch (const std::exception& e) {
        o["figures_error"] = e.what();
        std::fprintf(stderr, "warning: figures not drawn: %s\n", e.what());
      }
    }
  }
  if (spec.vtk) {
    // From the saved fields only, as `shearband vtk <out>` does from
    // summary.json's "outputs" (outputs_vtk.h): the same bytes.
    try {
      o["vtk"] = write_vtk(m.out, o);
    } catch (const std::exception& e) {
      o["vtk_error"] = e.what();
      std::fprintf(stderr, "warning: VTK files not written: %s\n", e.what());
    }
  }
  o["version"] = code_version();
  if (m.localises()) {
    const nlohmann::json& pk = summary.contains("peak") ? summary["peak"] : nlohmann::json::object();
    const nlohmann::json b = band_summary(m.out, m.state_numbers, pk.value("stress_ratio", std::nan("")),
                                          pk.value("axial_strain_at_peak_stress_ratio", std::nan("")),
                                          m.grain_diameter);
    if (!b.is_null()) summary["shear_band"] = b;
  }
  summary["outputs"] = o;
}

namespace {

nlohmann::json saved_state_json(const SavedState& s) {
  nlohmann::json bonds = nlohmann::json::array();
  for (const SavedBond& b : s.bonds) bonds.push_back({b.a, b.b, b.fn});
  nlohmann::json j = {{"snap", checkpoint::of(s.snap)}, {"walls", s.walls}, {"step", s.step}, {"q", s.q},
                      {"vel", checkpoint::of(s.vel)}, {"omega", s.omega}, {"bonds", bonds}};
  if (s.map) j["map"] = checkpoint::of(*s.map);
  if (s.polar) j["polar"] = checkpoint::of(*s.polar);
  return j;
}
SavedState saved_state(const nlohmann::json& j) {
  SavedState s;
  s.snap = checkpoint::snapshot(j.at("snap"));
  s.walls = j.at("walls").get<std::vector<std::array<double, 4>>>();
  s.step = j.at("step").get<std::int64_t>();
  s.q = j.at("q").get<double>();
  s.vel = checkpoint::vec2s(j.at("vel"));
  s.omega = j.at("omega").get<std::vector<double>>();
  for (const auto& b : j.at("bonds")) s.bonds.push_back({b.at(0).get<Index>(), b.at(1).get<Index>(), b.at(2).get<double>()});
  if (j.contains("map")) s.map = checkpoint::dissipation_map(j.at("map"));
  if (j.contains("polar")) s.polar = checkpoint::polar(j.at("polar"));
  return s;
}

}  // namespace

nlohmann::json BiaxialOutputs::checkpoint() const {
  const Impl& m = *impl_;
  nlohmann::json j;
  j["grains"] = m.grains;
  j["is_grain"] = m.is_grain;
  j["friction"] = m.friction;
  j["grain_diameter"] = m.grain_diameter;
  j["ref"] = checkpoint::of(m.ref);
  j["shape_offset"] = checkpoint::of(m.shape_offset);
  nlohmann::json nb = nlohmann::json::array();
  for (const BodyPair& p : m.neighbours) nb.push_back({p.i, p.j});
  j["neighbours"] = nb;
  if (m.map) j["map"] = checkpoint::of(*m.map);
  if (m.polar) j["polar"] = checkpoint::of(*m.polar);
  j["next_strain"] = m.next_strain;
  j["next_every"] = m.next_every;
  j["best_q"] = m.best_q;
  j["last_q"] = m.last_q;
  if (m.peak) j["peak"] = saved_state_json(*m.peak);
  if (m.prev) j["prev"] = checkpoint::of(*m.prev);
  nlohmann::json states = nlohmann::json::array();
  for (const StateInfo& s : m.states)
    states.push_back({{"tag", s.tag}, {"axial_strain", s.axial_strain}, {"step", s.step}, {"q", s.q},
                      {"dissipated", s.dissipated}, {"bands", s.bands}, {"frame", s.frame}});
  j["states"] = states;
  j["state_numbers"] = m.state_numbers;
  return j;
}

void BiaxialOutputs::resume(World& world, const nlohmann::json& j, std::vector<Circle> regions) {
  Impl& m = *impl_;
  m.grains = j.at("grains").get<std::vector<Index>>();
  m.is_grain = j.at("is_grain").get<std::vector<std::uint8_t>>();
  if (m.is_grain.size() != static_cast<std::size_t>(world.bodies().size()))
    throw std::invalid_argument("the outputs' bodies do not match the world's");
  m.set_include();
  m.friction = j.at("friction").get<double>();
  m.grain_diameter = j.at("grain_diameter").get<double>();
  m.regions = std::move(regions);
  m.ref = checkpoint::snapshot(j.at("ref"));
  m.shape_offset = checkpoint::vec2s(j.at("shape_offset"));
  m.neighbours.clear();
  for (const auto& p : j.at("neighbours")) m.neighbours.push_back({p.at(0).get<Index>(), p.at(1).get<Index>()});
  m.map.reset();
  m.polar.reset();
  if (j.contains("map")) m.map = checkpoint::dissipation_map(j.at("map"));
  if (j.contains("polar")) m.polar = checkpoint::polar(j.at("polar"));
  m.next_strain = j.at("next_strain").get<std::size_t>();
  m.next_every = j.at("next_every").get<std::int64_t>();
  m.best_q = j.at("best_q").get<double>();
  m.last_q = j.at("last_q").get<double>();
  m.peak.reset();
  m.prev.reset();
  if (j.contains("peak")) m.peak = saved_state(j.at("peak"));
  if (j.contains("prev")) m.prev = checkpoint::snapshot(j.at("prev"));
  m.states.clear();
  for (const auto& s : j.at("states"))
    m.states.push_back({s.at("tag").get<std::string>(), s.at("axial_strain").get<double>(), s.at("step").get<std::int64_t>(),
                        s.at("q").get<double>(), s.at("dissipated").get<bool>(), s.at("bands"),
                        s.at("frame").get<bool>()});
  m.state_numbers = j.at("state_numbers");
  if (m.map || m.polar) m.attach(world);
}

void render_outputs(const fs::path& out_dir) {
  const fs::path manifest = out_dir / "figures.json";
  if (!fs::exists(manifest))
    throw std::runtime_error(manifest.string() + ": not found (the run asked for no figures: add a [figures] section)");
  draw_figures(out_dir, read_json(manifest));
}

}  // namespace sb::cases
