// The VTK writer (cases/outputs/vtk_writer.h) against known bytes: RFC
// 4648's base64 vectors, IEEE 754 doubles and two's complement integers
// little endian, a hand-built two-point scene's file; the states' timeline
// (outputs_vtk.h); the keys output.vtk and fields.every_strain. Reading the
// files back with VTK's own reader is tests/test_vtk.py's (Debian's
// python3-vtk9), the movie tests/test_movie.sh's (ffprobe).
#include "cases/input/case_reader.h"
#include "cases/input/outputs_spec.h"
#include "cases/outputs/outputs_vtk.h"
#include "cases/outputs/vtk_writer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace sb::cases;

namespace {

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// The text between `attr="` and the next quote in the element naming `name`.
std::string attribute(const std::string& xml, const std::string& name, const std::string& attr) {
  const auto at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return "";
  const auto start = xml.rfind('<', at);
  const auto end = xml.find('>', at);
  const std::string element = xml.substr(start, end - start);
  const auto a = element.find(attr + "=\"");
  if (a == std::string::npos) return "";
  const auto v = a + attr.size() + 2;
  return element.substr(v, element.find('"', v) - v);
}

std::string appended(const std::string& xml) {
  const auto u = xml.find('_', xml.find("<AppendedData"));
  return xml.substr(u + 1, xml.find('\n', u) - u - 1);
}

}  // namespace

// RFC 4648 §10's test vectors.
TEST(VtkWriter, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(vtk::base64(bytes_of("")), "");
  EXPECT_EQ(vtk::base64(bytes_of("f")), "Zg==");
  EXPECT_EQ(vtk::base64(bytes_of("fo")), "Zm8=");
  EXPECT_EQ(vtk::base64(bytes_of("foo")), "Zm9v");
  EXPECT_EQ(vtk::base64(bytes_of("foob")), "Zm9vYg==");
  EXPECT_EQ(vtk::base64(bytes_of("fooba")), "Zm9vYmE=");
  EXPECT_EQ(vtk::base64(bytes_of("foobar")), "Zm9vYmFy");
  // Bytes above 0x7f and the last two letters of the alphabet.
  EXPECT_EQ(vtk::base64(std::vector<std::uint8_t>{0xfb, 0xff, 0xbf}), "+/+/");
}

// Values are little endian whatever the machine: 1.0 is 0x3ff0000000000000
// (IEEE 754 binary64), -2 as Int32 is 0xfffffffe.
TEST(VtkWriter, ArraysAreLittleEndian) {
  const double one[] = {1.0};
  EXPECT_EQ(vtk::float64("x", one).bytes, (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0xf0, 0x3f}));
  const std::int32_t ints[] = {1, -2};
  EXPECT_EQ(vtk::int32("i", ints).bytes, (std::vector<std::uint8_t>{1, 0, 0, 0, 0xfe, 0xff, 0xff, 0xff}));
  const double three[] = {1.0, 2.0, 3.0, 4.0};
  EXPECT_THROW(vtk::float64("v", three, 3), std::logic_error);  // 4 values are no whole 3-tuples
}

// Two points joined by one line with one cell value fn = 2.5: the counts,
// the byte order, and each array's block: base64 of [UInt64 byte count]
// [values] at its offset (the expected strings from Python's
// base64.b64encode(struct.pack('<Q', 8) + struct.pack('<d', 2.5)), and
// of '<Q', 48 with '<6d', 0, 0, 0, 1, 0, 0 for the points).
TEST(VtkWriter, AHandBuiltSceneHasItsCountsAndBlocks) {
  vtk::PolyData p;
  p.points = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  p.lines = {0, 1};
  const double fn[] = {2.5};
  p.cell_data.push_back(vtk::float64("fn", fn));
  const std::string xml = vtk::polydata_text(p);
  EXPECT_NE(xml.find("byte_order=\"LittleEndian\" header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"2\" NumberOfVerts=\"0\" NumberOfLines=\"1\""), std::string::npos);
  EXPECT_EQ(attribute(xml, "fn", "offset"), "0");
  EXPECT_EQ(attribute(xml, "fn", "type"), "Float64");
  const std::string data = appended(xml);
  EXPECT_EQ(data.substr(0, 24), "CAAAAAAAAAAAAAAAAAAEQA==");
  // The points follow at offset 24: 6 doubles, 48 bytes after their header.
  EXPECT_EQ(attribute(xml, "Points", "offset"), "24");
  EXPECT_EQ(attribute(xml, "Points", "NumberOfComponents"), "3");
  EXPECT_EQ(data.substr(24, 76),
            "MAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAAAAAAAAAAAAAAA=");  // '<Q', 48; '<6d'
  // An array whose length is not the cells' is refused.
  const double two[] = {1.0, 2.0};
  p.cell_data.push_back(vtk::float64("bad", two));
  EXPECT_THROW(vtk::polydata_text(p), std::logic_error);
}

TEST(VtkWriter, ACollectionListsEachPartAtItsTime) {
  const std::vector<vtk::CollectionEntry> e = {{0.0, 0, "grains_0.0000.vtp", "grains"},
                                               {0.0125, 1, "contacts_0.0100.vtp", "contacts"}};
  const std::string xml = vtk::collection_text(e);
  EXPECT_NE(xml.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(xml.find("<DataSet timestep=\"0\" group=\"\" part=\"0\" name=\"grains\" file=\"grains_0.0000.vtp\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("timestep=\"0.0125\" group=\"\" part=\"1\""), std::string::npos);
}

// States in step order, one per step: "end" on the 2% state's step is that
// state; the peak between them keeps its place.
TEST(VtkStates, TheTimelineHasOneStatePerStepInStepOrder) {
  const nlohmann::json states = {{"0.0100", {{"axial_strain", 0.0101}, {"step", 20}}},
                                 {"0.0200", {{"axial_strain", 0.0202}, {"step", 30}}},
                                 {"end", {{"axial_strain", 0.0202}, {"step", 30}}},
                                 {"peak", {{"axial_strain", 0.015}, {"step", 25}}}};
  const auto t = state_timeline(states);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].tag, "0.0100");
  EXPECT_EQ(t[1].tag, "peak");
  EXPECT_EQ(t[2].tag, "0.0200");
  EXPECT_EQ(t[2].step, 30);
}

// The keys: every_strain 0 (off) or at least the tags' 1e-4; output.vtk
// needs states to write.
TEST(VtkKeys, EveryStrainAndVtkAreValidated) {
  auto spec = [](const std::string& text) {
    CaseReader r = CaseReader::from_string(text, "t.toml");
    return read_outputs_spec(r);
  };
  EXPECT_DOUBLE_EQ(spec("[fields]\nevery_strain = 0.005\n")->every_strain, 0.005);
  EXPECT_TRUE(spec("[fields]\nevery_strain = 0.005\n")->writes_states());
  EXPECT_DOUBLE_EQ(spec("[fields]\n")->every_strain, 0.0);
  EXPECT_TRUE(spec("[output]\nvtk = true\n[fields]\npeak = true\n")->vtk);
  auto refused = [&](const std::string& text, const std::string& says) {
    try {
      spec(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("[fields]\nevery_strain = 5e-5\n", "fields.every_strain");
  refused("[fields]\nevery_strain = 0.6\n", "fields.every_strain");
  refused("[output]\nvtk = true\n", "output.vtk");
  refused("[output]\nvtk = true\n[fields]\npeak = false\nend = false\n", "output.vtk");
}
