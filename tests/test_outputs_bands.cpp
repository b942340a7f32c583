// The shear band as a run writes it (cases/outputs/outputs_bands.h): the
// json of a band built into a synthetic field, and the run's summary from
// a hand-made series whose friction angle, dilatancy angle and onset are
// worked out here by hand.
#include "cases/outputs/outputs_bands.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace sb;
using namespace sb::cases;

namespace {

constexpr double kPiHere = 3.14159265358979323846;

// Grains on a 100 x 170 grid of pitch d = 5 mm over 0.5 x 0.85 m; the
// value is 1 inside a band through the centre at `deg` from the x axis,
// `width` wide, 0.02 outside.
struct Field {
  std::vector<Vec2> centres;
  std::vector<double> values;
};

Field band_field(double deg, double width) {
  const double d = 5e-3, a = deg * kPiHere / 180.0;
  const Vec2 c(0.25, 0.425), n(-std::sin(a), std::cos(a));  // centre, unit normal of the band
  Field f;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 170; ++j) {
      const Vec2 p((i + 0.5) * d, (j + 0.5) * d);
      f.centres.push_back(p);
      f.values.push_back(std::abs((p - c).dot(n)) <= 0.5 * width ? 1.0 : 0.02);
    }
  return f;
}

}  // namespace

TEST(OutputsBands, ABuiltInBandIsWrittenWithItsAngleWidthAndImperfections) {
  const double d = 5e-3, width = 8.0 * d;  // m
  const Field f = band_field(60.0, width);
  // One circle on the band's centre line, one far from it.
  const double a = 60.0 * kPiHere / 180.0;
  const std::vector<Circle> regions = {{Vec2(0.25 + 0.15 * std::cos(a), 0.425 + 0.15 * std::sin(a)), 0.02},
                                       {Vec2(0.05, 0.80), 0.02}};
  const nlohmann::json j = bands_json(f.centres, f.values, d, regions);
  ASSERT_TRUE(j.is_array());
  ASSERT_GE(j.size(), 1u) << j.dump(1);
  const nlohmann::json& b = j[0];
  EXPECT_NEAR(b.at("inclination_deg").get<double>(), 60.0, 1.0);
  EXPECT_NEAR(b.at("angle_deg").get<double>(), 60.0, 1.0);
  EXPECT_NEAR(b.at("width_m").get<double>(), width, 0.1 * width);
  EXPECT_NEAR(b.at("width_diameters").get<double>(), 8.0, 0.8);
  ASSERT_EQ(b.at("passes_imperfections").size(), 2u);
  EXPECT_TRUE(b.at("passes_imperfections")[0].get<bool>());
  EXPECT_FALSE(b.at("passes_imperfections")[1].get<bool>());

  // The conjugate band (120 deg) folds to the same acute angle, 60.
  const nlohmann::json k = bands_json(band_field(120.0, width).centres, band_field(120.0, width).values, d, {});
  ASSERT_GE(k.size(), 1u);
  EXPECT_NEAR(k[0].at("inclination_deg").get<double>(), 120.0, 1.0);
  EXPECT_NEAR(k[0].at("angle_deg").get<double>(), 60.0, 1.0);
  EXPECT_TRUE(k[0].at("passes_imperfections").empty());
}

TEST(OutputsBands, SummaryAnglesAndOnsetFromAHandMadeSeries) {
  const fs::path out = fs::temp_directory_path() / ("shearband_test_bands_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  // Volumetric strain with slope d eps_v / d eps_a = -0.5 everywhere
  // (dilating): d eps_3 = d eps_v - d eps_a = -1.5 d eps_a, so
  // sin psi = -(1 - 1.5) / (1 + 1.5) = 0.2, psi = 11.537 deg. The
  // localisation index rises linearly from 0.1 at 0 to 0.5 at 2%: it
  // crosses 0.3 at 1%.
  {
    std::ofstream s(out / "series.csv");
    s << "axial_strain,volumetric_strain,localisation_index\n";
    for (int i = 0; i <= 40; ++i) {
      const double ea = 0.0005 * i;
      s << ea << "," << -0.5 * ea << "," << 0.1 + 20.0 * std::min(ea, 0.02) << "\n";
    }
  }
  const Field f = band_field(60.0, 0.04);
  nlohmann::json states;
  states["end"]["bands"]["effective_strain"] = bands_json(f.centres, f.values, 5e-3, {});
  // Peak stress ratio 0.5: sin phi = 0.5, phi = 30 deg.
  const nlohmann::json s = band_summary(out, states, 0.5, 0.01, 5e-3);
  fs::remove_all(out);
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s.at("state"), "end");
  const double psi = std::asin(0.2) * 180.0 / kPiHere;
  EXPECT_NEAR(s.at("angles").at("phi_peak_deg").get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(s.at("angles").at("psi_peak_deg").get<double>(), psi, 1e-6);
  EXPECT_NEAR(s.at("angles").at("mohr_coulomb_deg").get<double>(), 60.0, 1e-9);
  EXPECT_NEAR(s.at("angles").at("roscoe_deg").get<double>(), 45.0 + 0.5 * psi, 1e-6);
  EXPECT_NEAR(s.at("angles").at("arthur_deg").get<double>(), 45.0 + 0.25 * (30.0 + psi), 1e-6);
  EXPECT_NEAR(s.at("onset").at("axial_strain").get<double>(), 0.01, 1e-9);
  ASSERT_GE(s.at("bands").size(), 1u);
  const nlohmann::json& b = s.at("bands")[0];
  EXPECT_NEAR(b.at("minus_mohr_coulomb_deg").get<double>(), b.at("angle_deg").get<double>() - 60.0, 1e-9);

  // No effective-strain bands in any state: no summary.
  EXPECT_TRUE(band_summary(out, nlohmann::json::object(), 0.5, 0.01, 5e-3).is_null());
}
