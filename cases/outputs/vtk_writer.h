// VTK XML files written without the VTK library: PolyData (.vtp),
// ImageData (.vti) and a collection (.pvd), as ParaView and VTK's own
// readers (vtkXMLPolyDataReader, vtkXMLImageDataReader) take them.
//
// The format (VTK User's Guide, "VTK File Formats", XML section; VTK 9's
// vtkXMLWriter): every data array goes in one <AppendedData
// encoding="base64"> block after the XML, the element giving its byte
// `offset` into that block (counted in base64 characters after the leading
// '_'). Each array's block is one base64 stream (RFC 4648, with padding) of
//   [UInt64 byte count n][n bytes of values]
// (header_type="UInt64"; uncompressed data: header and values are encoded
// together, as vtkXMLWriter does). Every number is written little endian
// whatever the machine (byte_order="LittleEndian"), so the files are the
// same bytes everywhere.
//
//   <VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">
//     <PolyData><Piece NumberOfPoints=.. NumberOfVerts=.. NumberOfLines=..>
//       <PointData> arrays </PointData> <CellData> arrays </CellData>
//       <Points> x y z </Points>
//       <Verts> connectivity offsets </Verts> <Lines> connectivity offsets </Lines>
//     </Piece></PolyData>
//     <AppendedData encoding="base64">_...</AppendedData>
//   </VTKFile>
//
// Cells are ordered verts first, then lines (VTK's order for PolyData), so
// cell data holds the verts' values and then the lines'.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sb::cases::vtk {

// RFC 4648 §4 base64 with '=' padding.
std::string base64(std::span<const std::uint8_t> bytes);

// One named data array: its VTK type name, components per tuple and its
// values as little-endian bytes.
struct Array {
  std::string name;
  std::string type;  // "Float64", "Int32", "Int8", "UInt8"
  int components = 1;
  std::size_t tuples = 0;
  std::vector<std::uint8_t> bytes;  // little endian
};

Array float64(std::string name, std::span<const double> values, int components = 1);
Array int32(std::string name, std::span<const std::int32_t> values);
Array int8(std::string name, std::span<const std::int8_t> values);
Array uint8(std::string name, std::span<const std::uint8_t> values);

struct PolyData {
  std::vector<double> points;             // x, y, z per point (m)
  std::vector<std::int32_t> verts;        // one point index per vertex cell
  std::vector<std::int32_t> lines;        // two point indices per line cell
  std::vector<Array> point_data;          // one tuple per point
  std::vector<Array> cell_data;           // one tuple per cell: verts, then lines
  std::size_t point_count() const { return points.size() / 3; }
  std::size_t cell_count() const { return verts.size() + lines.size() / 2; }
};

// The whole .vtp file; throws std::logic_error when an array's tuple count
// is not its points' or cells'.
std::string polydata_text(const PolyData& p);

// A regular grid of nx x ny cells (one layer in z), values per cell.
struct ImageData {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0;  // m, lower-left corner of cell (0, 0)
  double dx = 0.0, dy = 0.0;  // m, cell size
  std::vector<Array> cell_data;  // nx * ny tuples, x fastest, from the bottom row
};
std::string imagedata_text(const ImageData& g);

// A .pvd collection: each dataset at its time and part (ParaView's PVD
// reader groups the parts of one time into a multiblock).
struct CollectionEntry {
  double time = 0.0;
  int part = 0;
  std::string file;  // relative to the .pvd
  std::string name;  // the block's name in ParaView
};
std::string collection_text(std::span<const CollectionEntry> entries);

}  // namespace sb::cases::vtk
