#include "cases/outputs/outputs_vtk.h"

#include "analysis/contact_stats.h"
#include "cases/input/outputs_spec.h"
#include "cases/outputs/output.h"
#include "cases/outputs/outputs_csv.h"
#include "cases/outputs/vtk_writer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The parts of a state in the collection, in part order.
enum Part { kGrains = 0, kContacts = 1, kBoundary = 2, kDissipation = 3 };
const char* kPartNames[] = {"grains", "contacts", "boundary", "dissipation"};

// Per-body kinematics of a state (fields/bodies_<tag>.csv).
struct BodyTable {
  std::vector<double> x, y;    // m, centroid
  std::vector<double> angle;   // rad, CCW+, accumulated
  std::vector<double> vx, vy;  // m/s
  std::vector<double> omega;   // rad/s, CCW+
};

std::optional<BodyTable> read_bodies(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  const CsvTable t = read_csv(file);
  BodyTable b{t.column("x"), t.column("y"), t.column("angle"), t.column("vx"), t.column("vy"), t.column("omega")};
  const auto id = t.column("body");
  for (std::size_t k = 0; k < id.size(); ++k)
    if (id[k] != static_cast<double>(k)) throw std::runtime_error(file.string() + ": bodies out of order");
  return b;
}

// A per-grain field file as value per body (NaN where not valid).
std::map<std::int64_t, double> read_field(const fs::path& file) {
  const CsvTable t = read_csv(file);
  std::map<std::int64_t, double> v;
  const std::size_t ci = t.col("id"), cv = t.col("value"), ok = t.col("valid");
  for (const auto& row : t.rows) v[static_cast<std::int64_t>(row[ci])] = row[ok] != 0.0 ? row[cv] : kNaN;
  return v;
}

std::int32_t index_of(double v, const std::string& what) {
  if (!(v >= 0.0 && v < 2147483647.0) || v != std::floor(v)) throw std::runtime_error(what + ": not an index");
  return static_cast<std::int32_t>(v);
}

void write_file(const fs::path& path, const std::string& text, nlohmann::json& files, const fs::path& out) {
  write_atomic(path, text);
  files.push_back(fs::relative(path, out).generic_string());
}

// grains_<tag>.vtp; the shape index -> point map is not needed (contacts
// carry their own end points).
vtk::PolyData grains_data(const fs::path& out, const StateRef& s, const CsvTable& shapes,
                          const std::optional<BodyTable>& bodies, const std::optional<BodyTable>& start) {
  vtk::PolyData p;
  std::vector<std::int32_t> body;
  std::vector<double> radius, velocity, spin, rotation;
  const std::size_t cb = shapes.col("body"), cx = shapes.col("x"), cy = shapes.col("y"), cr = shapes.col("r"),
                    cg = shapes.col("grain");
  for (const auto& row : shapes.rows) {
    if (row[cg] == 0.0) continue;
    const std::int32_t b = index_of(row[cb], "shapes_" + s.tag + ".csv body");
    p.verts.push_back(static_cast<std::int32_t>(body.size()));
    p.points.insert(p.points.end(), {row[cx], row[cy], 0.0});
    body.push_back(b);
    radius.push_back(row[cr]);
    if (bodies) {
      const auto k = static_cast<std::size_t>(b);
      velocity.insert(velocity.end(), {bodies->vx.at(k), bodies->vy.at(k), 0.0});
      spin.push_back(bodies->omega.at(k));
      if (start) rotation.push_back(bodies->angle.at(k) - start->angle.at(k));  // rad, as analysis/rotation.h
    }
  }
  p.point_data.push_back(vtk::int32("body", body));
  p.point_data.push_back(vtk::float64("radius", radius));
  if (bodies) {
    p.point_data.push_back(vtk::float64("velocity", velocity, 3));
    p.point_data.push_back(vtk::float64("spin", spin));
  }
  std::vector<std::string> fields;
  for (const auto& f : particle_field_names())
    if (s.has("fields/" + f + "_" + s.tag + ".csv") && (f != "rotation" || rotation.empty())) fields.push_back(f);
  if (!rotation.empty()) p.point_data.push_back(vtk::float64("rotation", rotation));
  for (const auto& f : fields) {
    const auto v = read_field(out / "fields" / (f + "_" + s.tag + ".csv"));
    std::vector<double> values;
    values.reserve(body.size());
    for (std::int32_t b : body) {
      const auto it = v.find(b);
      values.push_back(it != v.end() ? it->second : kNaN);
    }
    p.point_data.push_back(vtk::float64(f, values));
  }
  return p;
}

// contacts_<tag>.vtp from the contacts file (cases/outputs/outputs_fields.h).
vtk::PolyData contacts_data(const CsvTable& t, const std::optional<BodyTable>& bodies, double mu) {
  vtk::PolyData p;
  std::vector<std::int32_t> ba, bb;
  std::vector<double> normal, force, fn, ft, moment, im;
  std::vector<std::uint8_t> sliding, rolling;
  std::vector<std::int8_t> mode;
  const std::size_t ia = t.col("body_a"), ib = t.col("body_b"), xa = t.col("xa"), ya = t.col("ya"), xb = t.col("xb"),
                    yb = t.col("yb"), px = t.col("px"), py = t.col("py"), nx = t.col("nx"), ny = t.col("ny"),
                    cfn = t.col("fn"), cft = t.col("ft"), cm = t.col("m"), cs = t.col("sliding");
  for (const auto& r : t.rows) {
    const auto k = static_cast<std::int32_t>(p.points.size() / 3);
    p.points.insert(p.points.end(), {r[xa], r[ya], 0.0, r[xb], r[yb], 0.0});
    p.lines.insert(p.lines.end(), {k, k + 1});
    ba.push_back(index_of(r[ia], "contacts body_a"));
    bb.push_back(index_of(r[ib], "contacts body_b"));
    const Vec2 n(r[nx], r[ny]), tan = perp(n);  // t = perp(n): ft's direction (core/world.h ContactRecord)
    normal.insert(normal.end(), {n.x(), n.y(), 0.0});
    const Vec2 f = r[cfn] * n + r[cft] * tan;
    force.insert(force.end(), {f.x(), f.y(), 0.0});
    fn.push_back(r[cfn]);
    ft.push_back(r[cft]);
    moment.push_back(r[cm]);
    sliding.push_back(r[cs] != 0.0 ? 1 : 0);
    im.push_back(mu > 0.0 && r[cfn] > 0.0 ? std::abs(r[cft]) / (mu * r[cfn]) : kNaN);  // 001 Eq. 9
    if (bodies) {
      // 000's arcs as rates over an instant (contact_arcs in analysis/contact_stats.cpp over dt):
      // arms along n from s1's geometry, rotations relative to the pair line.
      const auto a = static_cast<std::size_t>(ba.back()), b = static_cast<std::size_t>(bb.back());
      const Vec2 xa_(r[xa], r[ya]), xb_(r[xb], r[yb]), pt(r[px], r[py]);
      const double ra = (pt - xa_).dot(n), rb = (xb_ - pt).dot(n);
      const Vec2 l = xb_ - xa_, dv(bodies->vx.at(b) - bodies->vx.at(a), bodies->vy.at(b) - bodies->vy.at(a));
      const double dalpha = l.squaredNorm() > 0.0 ? cross(l, dv) / l.squaredNorm() : 0.0;  // rad/s, CCW+
      const RollSlideMode m = classify_arcs(ra * (bodies->omega.at(a) - dalpha), rb * (bodies->omega.at(b) - dalpha));
      mode.push_back(static_cast<std::int8_t>(m));
      rolling.push_back(m == RollSlideMode::kPureRolling || m == RollSlideMode::kRollSlideOpposite ? 1 : 0);
    }
  }
  p.cell_data.push_back(vtk::int32("body_a", ba));
  p.cell_data.push_back(vtk::int32("body_b", bb));
  p.cell_data.push_back(vtk::float64("normal", normal, 3));
  p.cell_data.push_back(vtk::float64("force", force, 3));
  p.cell_data.push_back(vtk::float64("fn", fn));
  p.cell_data.push_back(vtk::float64("ft", ft));
  p.cell_data.push_back(vtk::float64("moment", moment));
  p.cell_data.push_back(vtk::uint8("sliding", sliding));
  p.cell_data.push_back(vtk::float64("mobilisation", im));
  if (bodies) {
    p.cell_data.push_back(vtk::int8("mode", mode));
    p.cell_data.push_back(vtk::uint8("rolling", rolling));
  }
  return p;
}

// boundary_<tag>.vtp: membrane discs, walls, bonds.
vtk::PolyData boundary_data(const fs::path& out, const StateRef& s, const CsvTable& shapes) {
  vtk::PolyData p;
  std::vector<double> radius;
  std::vector<std::int32_t> body;
  std::vector<std::uint8_t> kind;  // per cell
  std::vector<double> fn;          // per cell
  std::map<std::int32_t, std::int32_t> point_of_shape;
  const std::size_t cs = shapes.col("shape"), cb = shapes.col("body"), cx = shapes.col("x"), cy = shapes.col("y"),
                    cr = shapes.col("r"), cg = shapes.col("grain");
  auto add_shape = [&](const std::vector<double>& row) {
    const auto k = static_cast<std::int32_t>(radius.size());
    point_of_shape[index_of(row[cs], "shapes shape")] = k;
    p.points.insert(p.points.end(), {row[cx], row[cy], 0.0});
    radius.push_back(row[cr]);
    body.push_back(index_of(row[cb], "shapes body"));
    return k;
  };
  for (const auto& row : shapes.rows)
    if (row[cg] == 0.0) {
      p.verts.push_back(add_shape(row));
      kind.push_back(0);
      fn.push_back(kNaN);
    }
  const CsvTable walls = read_csv(out / "fields" / ("walls_" + s.tag + ".csv"));
  for (const auto& w : walls.rows) {
    const auto k = static_cast<std::int32_t>(radius.size());
    p.points.insert(p.points.end(), {w[walls.col("x0")], w[walls.col("y0")], 0.0, w[walls.col("x1")],
                                     w[walls.col("y1")], 0.0});
    radius.insert(radius.end(), {0.0, 0.0});
    body.insert(body.end(), {-1, -1});
    p.lines.insert(p.lines.end(), {k, k + 1});
    kind.push_back(1);
    fn.push_back(kNaN);
  }
  const std::string bonds_file = "fields/bonds_" + s.tag + ".csv";
  if (s.has(bonds_file)) {
    const CsvTable b = read_csv(out / bonds_file);
    for (const auto& row : b.rows) {
      std::int32_t ends[2];
      for (int e = 0; e < 2; ++e) {
        const std::int32_t shape = index_of(row[b.col(e == 0 ? "shape_a" : "shape_b")], "bonds shape");
        auto it = point_of_shape.find(shape);
        if (it == point_of_shape.end()) {  // a bonded grain: its point is added here
          if (static_cast<std::size_t>(shape) >= shapes.rows.size()) throw std::runtime_error(bonds_file + ": no such shape");
          add_shape(shapes.rows[static_cast<std::size_t>(shape)]);
          it = point_of_shape.find(shape);
        }
        ends[e] = it->second;
      }
      p.lines.insert(p.lines.end(), {ends[0], ends[1]});
      kind.push_back(2);
      fn.push_back(row[b.col("fn")]);
    }
  }
  p.point_data.push_back(vtk::int32("body", body));
  p.point_data.push_back(vtk::float64("radius", radius));
  // Cells are verts first, then lines in the order added: walls, bonds.
  p.cell_data.push_back(vtk::uint8("kind", kind));
  p.cell_data.push_back(vtk::float64("fn", fn));
  return p;
}

vtk::ImageData dissipation_data(const CsvTable& t, const nlohmann::json& grid) {
  const PixelGrid pg = pixel_grid(grid);
  vtk::ImageData g;
  g.nx = pg.nx;
  g.ny = pg.ny;
  g.x0 = pg.x0;
  g.y0 = pg.y0;
  g.dx = g.dy = pg.pixel;
  // The file is row-major from the bottom row, x fastest: VTK's cell order.
  g.cell_data.push_back(vtk::float64("dissipation", t.column("value")));
  return g;
}

}  // namespace

bool StateRef::has(const std::string& file) const {
  return files.is_array() && std::find(files.begin(), files.end(), file) != files.end();
}

std::vector<StateRef> state_timeline(const nlohmann::json& states) {
  std::vector<StateRef> all;
  for (auto it = states.begin(); it != states.end(); ++it)
    all.push_back({it.key(), it->at("axial_strain").get<double>(), it->at("step").get<std::int64_t>(),
                   it->contains("files") ? it->at("files") : nlohmann::json::array()});
  std::stable_sort(all.begin(), all.end(), [](const StateRef& a, const StateRef& b) {
    return a.step != b.step ? a.step < b.step : a.tag < b.tag;
  });
  std::vector<StateRef> out;
  for (StateRef& s : all)
    if (out.empty() || out.back().step != s.step) out.push_back(std::move(s));
  return out;
}

nlohmann::json write_vtk(const fs::path& out, const nlohmann::json& outputs) {
  if (!outputs.contains("states") || outputs.at("states").empty())
    throw std::runtime_error("the run saved no field states: give [fields] with strains, every_strain, peak or end");
  const std::vector<StateRef> states = state_timeline(outputs.at("states"));
  const double mu = outputs.value("grain_friction", 0.0);
  const fs::path dir = out / "vtk";
  fs::create_directories(dir);
  const std::optional<BodyTable> start = read_bodies(out / "fields" / "bodies_start.csv");
  nlohmann::json files = nlohmann::json::array(), tags = nlohmann::json::array();
  std::vector<vtk::CollectionEntry> entries;
  std::vector<bool> parts(4, false);
  for (const StateRef& s : states) {
    const std::string t = s.tag;
    auto entry = [&](Part part, const std::string& file) {
      entries.push_back({s.axial_strain, part, file, kPartNames[part]});
      parts[part] = true;
    };
    const CsvTable shapes = read_csv(out / "fields" / ("shapes_" + t + ".csv"));
    const std::optional<BodyTable> bodies =
        s.has("fields/bodies_" + t + ".csv") ? read_bodies(out / "fields" / ("bodies_" + t + ".csv")) : std::nullopt;
    write_file(dir / ("grains_" + t + ".vtp"), vtk::polydata_text(grains_data(out, s, shapes, bodies, start)), files,
               out);
    entry(kGrains, "grains_" + t + ".vtp");
    if (s.has("fields/contacts_" + t + ".csv")) {
      const CsvTable c = read_csv(out / "fields" / ("contacts_" + t + ".csv"));
      write_file(dir / ("contacts_" + t + ".vtp"), vtk::polydata_text(contacts_data(c, bodies, mu)), files, out);
      entry(kContacts, "contacts_" + t + ".vtp");
    }
    write_file(dir / ("boundary_" + t + ".vtp"), vtk::polydata_text(boundary_data(out, s, shapes)), files, out);
    entry(kBoundary, "boundary_" + t + ".vtp");
    if (s.has("fields/dissipation_" + t + ".csv") && outputs.contains("dissipation_grid")) {
      const CsvTable d = read_csv(out / "fields" / ("dissipation_" + t + ".csv"));
      write_file(dir / ("dissipation_" + t + ".vti"), vtk::imagedata_text(dissipation_data(d, outputs.at("dissipation_grid"))),
                 files, out);
      entry(kDissipation, "dissipation_" + t + ".vti");
    }
    tags.push_back(t);
  }
  write_file(dir / "states.pvd", vtk::collection_text(entries), files, out);
  nlohmann::json names = nlohmann::json::array();
  for (int k = 0; k < 4; ++k)
    if (parts[static_cast<std::size_t>(k)]) names.push_back(kPartNames[k]);
  return {{"collection", "vtk/states.pvd"}, {"time", "axial strain (-)"}, {"states", tags}, {"parts", names},
          {"files", files.size()}};
}

fs::path vtk_outputs(const fs::path& out_dir) {
  const nlohmann::json summary = read_json(out_dir / "summary.json");
  if (!summary.contains("outputs"))
    throw std::runtime_error((out_dir / "summary.json").string() + ": no \"outputs\" (not a biaxial run?)");
  write_vtk(out_dir, summary.at("outputs"));
  return out_dir / "vtk" / "states.pvd";
}

}  // namespace sb::cases
