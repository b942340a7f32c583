#include "cases/app/converge_plot.h"

#include "cases/outputs/outputs_figures.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#ifdef SHEARBAND_HAVE_RENDER
#include "render/plots.h"
#include "render/png_io.h"
#endif

namespace sb::cases {

void draw_converge_plot(const std::filesystem::path& png, const std::string& case_name, const std::string& key,
                        const ConvergeResult& r) {
#ifndef SHEARBAND_HAVE_RENDER
  (void)png, (void)case_name, (void)key, (void)r;
  throw std::runtime_error("this build of shearband has no renderer (render/ needs OSMesa, libpng and FreeType)");
#else
  namespace sr = sb::render;
  // The render layer draws linear axes: the diagram is drawn in log10 of
  // both quantities and says so on its axes. Points in increasing cost, so
  // each line is a work-precision curve.
  std::vector<std::size_t> order(r.rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::erase(order, r.reference.index);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return r.rows[a].measures.wall_s < r.rows[b].measures.wall_s; });
  auto lg = [](double v) { return v > 0.0 && std::isfinite(v) ? std::log10(v) : std::nan(""); };
  struct Measure {
    const char* label;
    double RunErrors::*member;
  };
  const Measure measures[] = {{"peak stress ratio", &RunErrors::peak_stress_ratio},
                              {"axial strain at peak", &RunErrors::strain_at_peak},
                              {"residual stress ratio", &RunErrors::residual_stress_ratio},
                              {"stress-ratio curve (L2)", &RunErrors::curve_l2}};
  std::vector<double> x;
  for (std::size_t i : order) x.push_back(lg(r.rows[i].measures.wall_s));
  std::vector<std::vector<double>> ys;
  for (const Measure& m : measures) {
    std::vector<double> y;
    for (std::size_t i : order) y.push_back(lg(r.rows[i].errors.*m.member));
    ys.push_back(std::move(y));
  }
  sr::CurvesPlot p;
  for (std::size_t k = 0; k < ys.size(); ++k) p.series.push_back({measures[k].label, x, ys[k], std::nullopt, false});
  for (std::size_t j = 0; j < order.size(); ++j)
    if (std::isfinite(x[j]) && std::isfinite(ys[0][j]))
      p.markers.push_back({sr::Marker::Kind::point, x[j], ys[0][j], r.rows[order[j]].value});
  p.x_label = "log10 wall time (s)";
  p.y_label = "log10 relative error against the reference";
  p.legend = sr::LegendPlace::bottom_left;
  sr::FigureOptions f;
  f.width = 1200;
  f.height = 900;
  f.title = case_name + ": " + key + " ladder; reference " + key + " = " + r.rows[r.reference.index].value;
  const sr::Plot plot = sr::plot_curves(p, f);
  sr::write_png(png.string(), plot.image,
                {{"case", case_name}, {"field", "converge " + key}, {"version", code_version()}});
#endif
}

}  // namespace sb::cases
