#include "cases/outputs/vtk_writer.h"

#include "cases/outputs/output.h"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace sb::cases::vtk {

namespace {

// The bytes of one value, least significant first (byte_order="LittleEndian").
template <class T>
void put_le(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.insert(out.end(), b, b + sizeof(T));
}

template <class T>
Array array_of(std::string name, const char* type, std::span<const T> values, int components) {
  if (components < 1 || values.size() % static_cast<std::size_t>(components) != 0)
    throw std::logic_error("vtk array " + name + ": " + std::to_string(values.size()) + " values for " +
                           std::to_string(components) + " components");
  Array a{std::move(name), type, components, values.size() / static_cast<std::size_t>(components), {}};
  a.bytes.reserve(values.size() * sizeof(T));
  for (const T& v : values) put_le(a.bytes, v);
  return a;
}

std::string xml_escaped(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// The <AppendedData> block being built and the arrays' elements pointing into it.
class Appended {
 public:
  // The DataArray element of `a` (its data appended to the block).
  std::string element(const Array& a, const std::string& indent) {
    std::string e = indent + "<DataArray type=\"" + a.type + "\" Name=\"" + xml_escaped(a.name) + "\"";
    if (a.components > 1) e += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    e += " format=\"appended\" offset=\"" + std::to_string(data_.size()) + "\"/>\n";
    std::vector<std::uint8_t> block;
    block.reserve(8 + a.bytes.size());
    put_le(block, static_cast<std::uint64_t>(a.bytes.size()));  // header_type="UInt64"
    block.insert(block.end(), a.bytes.begin(), a.bytes.end());
    data_ += base64(block);
    return e;
  }
  std::string block() const { return "  <AppendedData encoding=\"base64\">\n   _" + data_ + "\n  </AppendedData>\n"; }

 private:
  std::string data_;
};

void check_tuples(const std::vector<Array>& arrays, std::size_t n, const char* what) {
  for (const Array& a : arrays)
    if (a.tuples != n)
      throw std::logic_error("vtk " + std::string(what) + " array " + a.name + ": " + std::to_string(a.tuples) +
                             " tuples for " + std::to_string(n));
}

std::string head(const char* type) {
  return std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + type +
         "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
}

// <Verts> or <Lines>: connectivity and the offset past each cell's last point.
std::string cells(Appended& app, const char* tag, std::span<const std::int32_t> conn, int per_cell) {
  std::vector<std::int32_t> offsets(conn.size() / static_cast<std::size_t>(per_cell));
  for (std::size_t k = 0; k < offsets.size(); ++k) offsets[k] = static_cast<std::int32_t>((k + 1) * per_cell);
  std::string s = std::string("      <") + tag + ">\n";
  s += app.element(int32("connectivity", conn), "        ");  // one statement each: the block's order
  s += app.element(int32("offsets", offsets), "        ");
  return s + "      </" + tag + ">\n";
}

}  // namespace

std::string base64(std::span<const std::uint8_t> bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  const std::size_t rest = bytes.size() - i;  // 0, 1 or 2 bytes: 2 or 1 '=' (RFC 4648 §4)
  if (rest > 0) {
    std::uint32_t v = std::uint32_t{bytes[i]} << 16;
    if (rest == 2) v |= std::uint32_t{bytes[i + 1]} << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

Array float64(std::string name, std::span<const double> values, int components) {
  return array_of(std::move(name), "Float64", values, components);
}
Array int32(std::string name, std::span<const std::int32_t> values) {
  return array_of(std::move(name), "Int32", values, 1);
}
Array int8(std::string name, std::span<const std::int8_t> values) { return array_of(std::move(name), "Int8", values, 1); }
Array uint8(std::string name, std::span<const std::uint8_t> values) {
  return array_of(std::move(name), "UInt8", values, 1);
}

std::string polydata_text(const PolyData& p) {
  if (p.points.size() % 3 != 0 || p.lines.size() % 2 != 0)
    throw std::logic_error("vtk polydata: points must be x, y, z triples and lines point pairs");
  const std::size_t np = p.point_count(), nc = p.cell_count();
  check_tuples(p.point_data, np, "point");
  check_tuples(p.cell_data, nc, "cell");
  for (std::int32_t k : p.verts)
    if (k < 0 || static_cast<std::size_t>(k) >= np) throw std::logic_error("vtk polydata: a vertex outside the points");
  for (std::int32_t k : p.lines)
    if (k < 0 || static_cast<std::size_t>(k) >= np) throw std::logic_error("vtk polydata: a line outside the points");
  Appended app;
  std::string s = head("PolyData");
  s += "  <PolyData>\n    <Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfVerts=\"" +
       std::to_string(p.verts.size()) + "\" NumberOfLines=\"" + std::to_string(p.lines.size() / 2) +
       "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  s += "      <PointData>\n";
  for (const Array& a : p.point_data) s += app.element(a, "        ");
  s += "      </PointData>\n      <CellData>\n";
  for (const Array& a : p.cell_data) s += app.element(a, "        ");
  s += "      </CellData>\n      <Points>\n";
  s += app.element(float64("Points", p.points, 3), "        ");
  s += "      </Points>\n";
  s += cells(app, "Verts", p.verts, 1);
  s += cells(app, "Lines", p.lines, 2);
  s += "    </Piece>\n  </PolyData>\n";
  s += app.block();
  s += "</VTKFile>\n";
  return s;
}

std::string imagedata_text(const ImageData& g) {
  if (g.nx < 1 || g.ny < 1) throw std::logic_error("vtk image data: needs at least one cell");
  check_tuples(g.cell_data, static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny), "cell");
  // Extents count points: nx cells span points 0..nx; z is one point layer
  // (a 2D grid of pixels, nx * ny cells).
  const std::string extent = "0 " + std::to_string(g.nx) + " 0 " + std::to_string(g.ny) + " 0 0";
  Appended app;
  std::string s = head("ImageData");
  s += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + format_double(g.x0) + " " + format_double(g.y0) +
       " 0\" Spacing=\"" + format_double(g.dx) + " " + format_double(g.dy) + " " + format_double(g.dx) + "\">\n";
  s += "    <Piece Extent=\"" + extent + "\">\n      <PointData>\n      </PointData>\n      <CellData>\n";
  for (const Array& a : g.cell_data) s += app.element(a, "        ");
  s += "      </CellData>\n    </Piece>\n  </ImageData>\n";
  s += app.block();
  s += "</VTKFile>\n";
  return s;
}

std::string collection_text(std::span<const CollectionEntry> entries) {
  std::string s = head("Collection");
  s += "  <Collection>\n";
  for (const CollectionEntry& e : entries)
    s += "    <DataSet timestep=\"" + format_double(e.time) + "\" group=\"\" part=\"" + std::to_string(e.part) +
         "\" name=\"" + xml_escaped(e.name) + "\" file=\"" + xml_escaped(e.file) + "\"/>\n";
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

}  // namespace sb::cases::vtk
