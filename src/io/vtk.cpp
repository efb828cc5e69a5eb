#include "silo/io/vtk.hpp"

#include <bit>
#include <cmath>
#include <stdexcept>

#include "silo/io/output.hpp"

namespace silo::io {
namespace {

void check_sizes(const PointCloud& c) {
  for (const auto& f : c.fields)
    if (f.values.size() != c.points.size() * std::size_t(f.components))
      throw std::logic_error("PointCloud field " + f.name + ": size does not match the points");
}

// One XML DataArray, binary: VTK reads a UInt64 byte count and then the data,
// each base64-encoded on its own (as vtkXMLWriter writes uncompressed data).
template <class T>
void binary_array(std::ostream& out, const char* type, const std::string& name, int components,
                  const std::vector<T>& v) {
  const std::uint64_t bytes = v.size() * sizeof(T);
  out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
      << "\" format=\"binary\">" << base64(&bytes, sizeof bytes) << base64(v.data(), bytes)
      << "</DataArray>\n";
}

void field_array(std::ostream& out, const PointField& f) {
  if (!f.integer) return binary_array(out, "Float64", f.name, f.components, f.values);
  std::vector<std::int32_t> ints(f.values.size());
  for (std::size_t i = 0; i < ints.size(); ++i) ints[i] = static_cast<std::int32_t>(std::lround(f.values[i]));
  binary_array(out, "Int32", f.name, f.components, ints);
}

}  // namespace

void PointCloud::add_scalar(std::string name, std::vector<double> v, bool integer) {
  fields.push_back({std::move(name), 1, integer, std::move(v)});
}

void PointCloud::add_vector(std::string name, const std::vector<Vec3>& v) {
  PointField f{std::move(name), 3, false, {}};
  f.values.reserve(3 * v.size());
  for (const Vec3& x : v) f.values.insert(f.values.end(), {x.x(), x.y(), x.z()});
  fields.push_back(std::move(f));
}

void write_legacy_vtk(std::ostream& out, const PointCloud& c, const std::string& title) {
  check_sizes(c);
  const std::size_t n = c.points.size();
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  for (const Vec3& p : c.points)
    out << format_double(p.x()) << ' ' << format_double(p.y()) << ' ' << format_double(p.z()) << '\n';
  out << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
  out << "POINT_DATA " << n << '\n';
  for (const auto& f : c.fields) {
    const char* type = f.integer ? "int" : "double";
    if (f.components == 3)
      out << "VECTORS " << f.name << ' ' << type << '\n';
    else
      out << "SCALARS " << f.name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < f.values.size(); ++i)
      out << (f.integer ? std::to_string(std::lround(f.values[i])) : format_double(f.values[i]))
          << ((i + 1) % std::size_t(f.components) == 0 ? '\n' : ' ');
  }
}

void write_vtp(std::ostream& out, const PointCloud& c) {
  check_sizes(c);
  const std::size_t n = c.points.size();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\""
      << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n";
  binary_array(out, "Float64", "Points", 3, c.points);
  out << "</Points>\n<Verts>\n";
  std::vector<std::int64_t> conn(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) conn[i] = std::int64_t(i), offsets[i] = std::int64_t(i + 1);
  binary_array(out, "Int64", "connectivity", 1, conn);
  binary_array(out, "Int64", "offsets", 1, offsets);
  out << "</Verts>\n<PointData>\n";
  for (const auto& f : c.fields) field_array(out, f);
  out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

std::string pvd_text(const PvdFrames& frames) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : frames)
    out += "<DataSet timestep=\"" + format_double(t) + "\" part=\"0\" file=\"" + file + "\"/>\n";
  return out + "</Collection>\n</VTKFile>\n";
}

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes; i += 3) {
    const std::uint32_t w = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += kDigits[(w >> s) & 63];
  }
  if (i < bytes) {
    const std::uint32_t w = (std::uint32_t(p[i]) << 16) | (i + 1 < bytes ? std::uint32_t(p[i + 1]) << 8 : 0);
    out += kDigits[(w >> 18) & 63];
    out += kDigits[(w >> 12) & 63];
    out += i + 1 < bytes ? kDigits[(w >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace silo::io
