// Tests of render/ building blocks: colour maps, ranges, number formatting,
// PNG files and text. Expected values come from outside the code under test
// (published colours, hand-computed percentiles, the PNG chunk layout).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/font.h"
#include "render/format.h"
#include "render/image.h"
#include "render/png_io.h"
#include "render/scene.h"

namespace sr = sb::render;

#include "lsan_mesa.h"

namespace {

// CIE L* of an sRGB colour (CIE 15:2004), computed here independently.
double lightness(sr::Rgba8 c) {
  auto lin = [](double v) {
    v /= 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126729 * lin(c.r) + 0.7151522 * lin(c.g) + 0.0721750 * lin(c.b);
  const double d = 6.0 / 29.0;
  const double f = y > d * d * d ? std::cbrt(y) : y / (3 * d * d) + 4.0 / 29.0;
  return 116.0 * f - 16.0;
}

void expect_near_rgb(sr::Rgba8 got, int r, int g, int b, int tol) {
  EXPECT_NEAR(got.r, r, tol);
  EXPECT_NEAR(got.g, g, tol);
  EXPECT_NEAR(got.b, b, tol);
}

std::filesystem::path temp_dir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("shearband_render_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<unsigned char> file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Chunk types in file order, parsed from the PNG layout (signature, then
// length / type / data / CRC), without libpng.
std::vector<std::string> chunk_types(const std::vector<unsigned char>& b) {
  std::vector<std::string> types;
  std::size_t i = 8;
  while (i + 8 <= b.size()) {
    const std::size_t len = (std::size_t{b[i]} << 24) | (std::size_t{b[i + 1]} << 16) | (std::size_t{b[i + 2]} << 8) | b[i + 3];
    types.emplace_back(reinterpret_cast<const char*>(&b[i + 4]), 4);
    i += 12 + len;
  }
  return types;
}

}  // namespace

TEST(Colormap, ViridisMatchesPublishedAnchors) {
  // matplotlib viridis: #440154 at 0, #21918C at 0.5, #FDE725 at 1.
  const auto& v = sr::Colormap::viridis();
  expect_near_rgb(v.at(0.0), 0x44, 0x01, 0x54, 4);
  expect_near_rgb(v.at(0.5), 0x21, 0x91, 0x8C, 4);
  expect_near_rgb(v.at(1.0), 0xFD, 0xE7, 0x25, 4);
  // Clamped outside [0, 1]; NaN is the no-data colour, not an end.
  EXPECT_EQ(v.at(-3.0), v.at(0.0));
  EXPECT_EQ(v.at(7.0), v.at(1.0));
  EXPECT_EQ(v.at(std::numeric_limits<double>::quiet_NaN()), sr::Colormap::nan_color());
}

TEST(Colormap, ViridisLightnessRisesMonotonically) {
  // The property that makes it a sequential map: L* increases with t,
  // from ~33 to ~97, about 0.25 per entry. Rounding to bytes may wobble
  // neighbours by a few hundredths, so steps of one entry are allowed to
  // dip by 0.1 and steps of eight must rise.
  const auto& v = sr::Colormap::viridis();
  for (int i = 1; i < sr::Colormap::size; ++i) {
    EXPECT_GT(lightness(v.entry(i)), lightness(v.entry(i - 1)) - 0.1) << "entry " << i;
    if (i >= 8) {
      EXPECT_GT(lightness(v.entry(i)), lightness(v.entry(i - 8)) + 0.5) << "entry " << i;
    }
  }
  EXPECT_GT(lightness(v.entry(sr::Colormap::size - 1)) - lightness(v.entry(0)), 55.0);
}

TEST(Colormap, DivergingIsNeutralAtMiddleAndSymmetric) {
  const auto& d = sr::Colormap::cool_warm();
  const sr::Rgba8 mid = d.at(0.5);
  EXPECT_LE(std::abs(mid.r - mid.g), 1);
  EXPECT_LE(std::abs(mid.g - mid.b), 1);
  EXPECT_GT(lightness(mid), 80.0);  // white-ish
  // Moreland's end points: sRGB (59, 76, 192) and (180, 4, 38).
  expect_near_rgb(d.at(0.0), 59, 76, 192, 2);
  expect_near_rgb(d.at(1.0), 180, 4, 38, 2);
  // Blue below, red above; equal lightness at t and 1 - t.
  EXPECT_GT(d.at(0.1).b, d.at(0.1).r + 60);
  EXPECT_GT(d.at(0.9).r, d.at(0.9).b + 60);
  for (int i = 0; i < sr::Colormap::size; ++i) {
    const double l1 = lightness(d.entry(i)), l2 = lightness(d.entry(sr::Colormap::size - 1 - i));
    EXPECT_NEAR(l1, l2, 2.0) << "entry " << i;
  }
}

TEST(RobustRange, PercentilesOfAKnownArray) {
  std::vector<double> v(101);
  for (int i = 0; i <= 100; ++i) v[static_cast<std::size_t>(i)] = i;
  std::shuffle(v.begin(), v.end(), std::mt19937(7));
  v.push_back(std::numeric_limits<double>::quiet_NaN());  // ignored
  v.push_back(std::numeric_limits<double>::infinity());   // ignored
  const sr::ValueRange r = sr::robust_range(v, 2.0, 98.0);
  EXPECT_DOUBLE_EQ(r.lo, 2.0);
  EXPECT_DOUBLE_EQ(r.hi, 98.0);
  // Linear interpolation between order statistics: 25th of {1,2,3,4} is
  // 1 + 0.75 (2 - 1) = 1.75, 90th is 3 + 0.7 (4 - 3) = 3.7.
  const std::vector<double> small{4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(sr::robust_range(small, 25.0, 90.0).lo, 1.75);
  EXPECT_DOUBLE_EQ(sr::robust_range(small, 25.0, 90.0).hi, 3.7);
  EXPECT_THROW(sr::robust_range(std::vector<double>{}, 2, 98), sr::RenderInputError);
  EXPECT_THROW(sr::robust_range(small, 60, 40), sr::RenderInputError);
}

TEST(ColorScale, StatesItsRangeAndCentresDivergingOnZero) {
  const std::vector<double> v{-0.2, 0.0, 0.1, 0.5, 0.4};
  const sr::ColorScale fixed(sr::Colormap::viridis(), sr::RangeSpec::fixed(0.0, 2.0), v);
  EXPECT_EQ(fixed.note(), "range: fixed");
  EXPECT_DOUBLE_EQ(fixed.lo(), 0.0);
  EXPECT_DOUBLE_EQ(fixed.hi(), 2.0);
  EXPECT_EQ(fixed.color(0.5), sr::Colormap::viridis().at(0.25));

  const sr::ColorScale pct(sr::Colormap::viridis(), sr::RangeSpec::percentile(0, 100), v);
  EXPECT_EQ(pct.note(), "range: 0\u2013100 percentile");
  EXPECT_DOUBLE_EQ(pct.lo(), -0.2);
  EXPECT_DOUBLE_EQ(pct.hi(), 0.5);

  const sr::ColorScale div(sr::Colormap::cool_warm(), sr::RangeSpec::percentile(0, 100), v);
  EXPECT_DOUBLE_EQ(div.lo(), -0.5);
  EXPECT_DOUBLE_EQ(div.hi(), 0.5);
  EXPECT_EQ(div.color(0.0), sr::Colormap::cool_warm().entry(sr::Colormap::size / 2));
  EXPECT_NE(div.note().find("symmetric about 0"), std::string::npos);
  EXPECT_THROW(sr::ColorScale(sr::Colormap::viridis(), sr::RangeSpec::fixed(1, 1), v), sr::RenderInputError);
}

TEST(Format, RoundTicksAndLocaleFreeLabels) {
  const sr::Ticks t = sr::ticks_inside(0.0, 0.28, 6);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_DOUBLE_EQ(t.step, 0.05);
  EXPECT_EQ(t.labels.front(), "0.00");
  EXPECT_EQ(t.labels.back(), "0.25");
  const sr::Ticks neg = sr::ticks_inside(-1.0, 1.0, 5);
  EXPECT_EQ(neg.labels.front(), "\u22121.0");  // typographic minus
  EXPECT_EQ(sr::format_fixed(-0.0001, 2), "0.00");  // no "-0.00"
  const sr::Ticks big = sr::ticks_inside(0.0, 6.0e6, 4);
  EXPECT_EQ(big.exponent, 6);
  EXPECT_EQ(big.labels.back(), "6");
  EXPECT_EQ(big.factor, "\u00d710\u2076");
  const sr::NiceRange r = sr::nice_range(0.13, 9.2, 6);
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.hi, 10.0);
}

TEST(Png, RoundTripKeepsPixelsAndTextAndWritesNoTime) {
  const auto dir = temp_dir();
  std::mt19937 rng(3);
  for (bool alpha : {false, true}) {
    sr::Image img(37, 23);
    for (auto& b : img.bytes()) b = static_cast<std::uint8_t>(rng());
    if (!alpha) {
      for (std::size_t i = 3; i < img.bytes().size(); i += 4) img.bytes()[i] = 255;
    }
    const sr::PngMetadata meta{{"case", "quick/biaxial"},
                               {"field", "effective_strain"},
                               {"axial_strain", "0.021"},
                               {"version", "0.1.0"},
                               {"range", "2\u201398 percentile"}};  // UTF-8: goes to iTXt
    const auto path = (dir / (alpha ? "rgba.png" : "rgb.png")).string();
    sr::write_png(path, img, meta);
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    const sr::PngFile back = sr::read_png(path);
    ASSERT_EQ(back.image.width(), 37);
    ASSERT_EQ(back.image.height(), 23);
    EXPECT_TRUE(back.image.bytes() == img.bytes());
    EXPECT_EQ(back.metadata, meta);
    const auto types = chunk_types(file_bytes(path));
    EXPECT_EQ(std::count(types.begin(), types.end(), "tIME"), 0);
    EXPECT_EQ(std::count(types.begin(), types.end(), "tEXt"), 4);
    EXPECT_EQ(std::count(types.begin(), types.end(), "iTXt"), 1);
    EXPECT_EQ(types.front(), "IHDR");
    EXPECT_EQ(types.back(), "IEND");
  }
  std::filesystem::remove_all(dir);
}

TEST(Png, ErrorsNameThePath) {
  const std::string bad = "/nonexistent_dir_for_shearband/figure.png";
  try {
    sr::write_png(bad, sr::Image(4, 4));
    FAIL() << "expected RenderError";
  } catch (const sr::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_for_shearband/figure.png"), std::string::npos);
  }
  try {
    sr::read_png(bad);
    FAIL() << "expected RenderError";
  } catch (const sr::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
  }
  EXPECT_THROW(sr::write_png("/tmp/x.png", sr::Image(2, 2), {{"", "empty key"}}), sr::RenderInputError);
}

TEST(Png, RewriteReplacesAtomically) {
  const auto dir = temp_dir();
  const auto path = (dir / "f.png").string();
  sr::write_png(path, sr::Image(8, 8, sr::colors::black));
  sr::write_png(path, sr::Image(5, 6, sr::colors::white));
  const sr::PngFile back = sr::read_png(path);
  EXPECT_EQ(back.image.width(), 5);
  EXPECT_EQ(back.image.at(2, 2), sr::colors::white);
  std::filesystem::remove_all(dir);
}

namespace {
bool is_ink(sr::Rgba8 c) { return c.r < 250 || c.g < 250 || c.b < 250; }
}  // namespace

TEST(Text, GlyphsAreDrawnInsideTheirBoxOnly) {
  sr::Image img(420, 120);
  const sr::Font& font = sr::Font::standard();
  const sr::PixelRect box = font.draw(img, "Shear band", 40, 30, 20, sr::HAlign::left, sr::VAlign::top, sr::colors::black);
  const sr::TextMetrics m = font.measure("Shear band", 40);
  EXPECT_DOUBLE_EQ(box.x0, 30);
  EXPECT_DOUBLE_EQ(box.y0, 20);
  EXPECT_DOUBLE_EQ(box.width(), m.width);
  EXPECT_DOUBLE_EQ(box.height(), m.height());
  EXPECT_GT(m.width, 150);  // ten glyphs at 40 px, not an empty string
  int inside = 0, outside = 0, dark = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const sr::Rgba8 c = img.at(x, y);
      const bool in = box.contains(x, y);
      if (is_ink(c)) (in ? inside : outside)++;
      if (c.r < 60) ++dark;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(dark, 500);  // solid stroke interiors, not just faint fringes
  EXPECT_EQ(outside, 0);
}

TEST(Text, LetterOHasAHole) {
  // A real outline glyph: the centre of an "O" is background, its left and
  // right strokes are ink.
  sr::Image img(100, 100);
  const sr::PixelRect b = sr::Font::standard().draw(img, "O", 60, 50, 50, sr::HAlign::center, sr::VAlign::middle,
                                                    sr::colors::black);
  int x0 = 100, x1 = -1, y0 = 100, y1 = -1;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (img.at(x, y).r < 128) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  ASSERT_GT(x1, x0 + 20);
  ASSERT_GT(y1, y0 + 20);
  EXPECT_GE(x0, b.x0);
  EXPECT_LE(x1, b.x1);
  const int cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  EXPECT_EQ(img.at(cx, cy), sr::colors::white);
  EXPECT_LT(img.at(x0 + 2, cy).r, 128);
  EXPECT_LT(img.at(x1 - 2, cy).r, 128);
}

TEST(Text, VerticalTextStaysInItsRotatedBox) {
  sr::Image img(120, 300);
  const sr::PixelRect box =
      sr::Font::standard().draw(img, "stress (MPa)", 24, 60, 150, sr::HAlign::center, sr::VAlign::middle, sr::colors::black, true);
  EXPECT_GT(box.height(), box.width());  // reads bottom to top
  int inside = 0, outside = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (is_ink(img.at(x, y))) (box.contains(x, y) ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 300);
  EXPECT_EQ(outside, 0);
}

TEST(Scene, TextIsCompositedOverGeometry) {
  // Text through the scene's render pass lands in its band and nowhere else.
  sr::Scene s(400, 120, 4);
  s.text("effective strain", 24, 200, 10, sr::HAlign::center, sr::VAlign::top);
  const sr::Image img = s.render();
  const sr::TextMetrics m = sr::Font::standard().measure("effective strain", 24);
  int in_band = 0, elsewhere = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (!is_ink(img.at(x, y))) continue;
      const bool band = y >= 10 && y < 10 + m.height() && x >= 200 - m.width / 2 - 1 && x <= 200 + m.width / 2 + 1;
      (band ? in_band : elsewhere)++;
    }
  }
  EXPECT_GT(in_band, 200);
  EXPECT_EQ(elsewhere, 0);
}

namespace {
// Ink coverage of a black drawing on white, in pixels: sum of (255 - r) / 255.
double coverage(const sr::Image& img, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) sum += (255.0 - img.at(x, y).r) / 255.0;
  }
  return sum;
}
}  // namespace

TEST(Scene, DiscsAreRoundWithTheRightArea) {
  // Sprite path (r k <= 100 px) and polygon path (r k > 100 px): the
  // anti-aliased coverage adds up to pi r^2, and is the same left and right,
  // above and below (round, not a polygon with a flat side).
  for (double r : {2.5, 6.0, 40.0, 90.0}) {
    sr::Scene s(240, 240, 4);
    s.disc(120.3, 119.6, r, sr::colors::black);
    const sr::Image img = s.render();
    const double area = coverage(img, 0, 0, 240, 240);
    EXPECT_NEAR(area, std::numbers::pi * r * r, 0.03 * std::numbers::pi * r * r + 1.0) << "r = " << r;
    const double left = coverage(img, 0, 0, 120, 240), right = area - left;
    const double top = coverage(img, 0, 0, 240, 120), bottom = area - top;
    // The centre is 0.3 px right of and 0.4 px above the pixel boundary at 120.
    EXPECT_NEAR(right - left, 2 * 0.3 * 2 * r, 0.05 * area + 1.0) << "r = " << r;
    EXPECT_NEAR(top - bottom, 2 * 0.4 * 2 * r, 0.05 * area + 1.0) << "r = " << r;
  }
}

TEST(Scene, DiscsAcrossTileSeamsAreWhole) {
  // At k = 4 a tile is 512 x 512 px: seams at 512 and 1024. Sprites (and a
  // polygon disc) centred on either side of a seam paint both sides.
  sr::Scene s(1100, 1100, 4);
  const sr::Rgba8 c{30, 140, 200, 255};
  const std::vector<double> offsets{-5.0, -2.0, 0.0, 3.0, 5.5};
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    s.disc(512.0 + offsets[i], 100.0 + 40.0 * i, 6.0, c);  // across x = 512
    s.disc(100.0 + 40.0 * i, 1024.0 + offsets[i], 6.0, c);  // across y = 1024
  }
  s.disc(1024.5, 511.5, 8.0, c);  // on a tile corner
  s.disc(512.0, 700.0, 50.0, c);  // polygon path
  const sr::Image img = s.render();
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const int cy = static_cast<int>(100.0 + 40.0 * i), cx = static_cast<int>(100.0 + 40.0 * i);
    for (int d = -4; d <= 4; ++d) {
      EXPECT_EQ(img.at(static_cast<int>(std::floor(512.0 + offsets[i])) + d, cy), c) << i << " " << d;
      EXPECT_EQ(img.at(cx, static_cast<int>(std::floor(1024.0 + offsets[i])) + d), c) << i << " " << d;
    }
  }
  for (int d = -5; d <= 5; ++d) {
    EXPECT_EQ(img.at(1024 + d, 511), c) << d;
    EXPECT_EQ(img.at(1024, 511 + d), c) << d;
    EXPECT_EQ(img.at(512 + 8 * d, 700), c) << d;
  }
}

TEST(Text, MissingFontNamesThePath) {
  try {
    sr::Font font("/nonexistent/NoSuchFont.ttf");
    FAIL() << "expected RenderError";
  } catch (const sr::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/NoSuchFont.ttf"), std::string::npos);
  }
}
