// The VTK writers: base64 against RFC 4648's vectors, a .vtp whose arrays
// decode back to the very doubles written, the legacy file's sections and
// the .pvd collection.

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "silo/io/vtk.hpp"

namespace silo::io {
namespace {

std::string b64(const std::string& s) { return base64(s.data(), s.size()); }

std::string unbase64(const std::string& s) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t w = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    w = (w << 6) | std::uint32_t(digits.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += char((w >> bits) & 0xff);
    }
  }
  return out;
}

TEST(Vtk, Base64MatchesRfc4648) {
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

PointCloud two_points() {
  PointCloud c;
  c.points = {Vec3(0.1, -2.5e-3, 1.0 / 3.0), Vec3(1e-300, 7, -0.0)};
  c.add_scalar("radius_m", {0.003, 0.0025});
  c.add_vector("velocity_m_s", {Vec3(1, 2, 3), Vec3(-4, 5, -6)});
  c.add_scalar("contacts", {3, 0}, true);
  return c;
}

// The decoded bytes of the DataArray named `name`: its UInt64 byte count, then the data.
std::string array_bytes(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  EXPECT_NE(at, std::string::npos) << name;
  const auto b = xml.find('>', at) + 1;
  const std::string text = xml.substr(b, xml.find("</DataArray>", b) - b);
  const std::string count = unbase64(text.substr(0, 12));  // 8 bytes -> 12 digits with padding
  std::uint64_t n = 0;
  std::memcpy(&n, count.data(), 8);
  const std::string data = unbase64(text.substr(12));
  EXPECT_EQ(data.size(), n) << name;
  return data;
}

TEST(Vtk, VtpArraysDecodeToTheDoublesWritten) {
  const PointCloud c = two_points();
  std::ostringstream out;
  write_vtp(out, c);
  const std::string xml = out.str();
  EXPECT_NE(xml.find("NumberOfPoints=\"2\" NumberOfVerts=\"2\""), std::string::npos);
  const std::string pts = array_bytes(xml, "Points");
  ASSERT_EQ(pts.size(), 6 * sizeof(double));
  EXPECT_EQ(std::memcmp(pts.data(), c.points.data(), pts.size()), 0);
  const std::string vel = array_bytes(xml, "velocity_m_s");
  ASSERT_EQ(vel.size(), 6 * sizeof(double));
  EXPECT_EQ(std::memcmp(vel.data(), c.fields[1].values.data(), vel.size()), 0);
  const std::string n = array_bytes(xml, "contacts");
  ASSERT_EQ(n.size(), 2 * sizeof(std::int32_t));
  std::int32_t ints[2];
  std::memcpy(ints, n.data(), sizeof ints);
  EXPECT_EQ(ints[0], 3);
  EXPECT_EQ(ints[1], 0);
  EXPECT_NE(xml.find("type=\"Int32\" Name=\"contacts\""), std::string::npos);
  EXPECT_EQ(array_bytes(xml, "offsets").size(), 2 * sizeof(std::int64_t));
}

TEST(Vtk, LegacyFileHasPointsVerticesAndFields) {
  std::ostringstream out;
  write_legacy_vtk(out, two_points(), "test");
  EXPECT_EQ(out.str(),
            "# vtk DataFile Version 3.0\ntest\nASCII\nDATASET POLYDATA\nPOINTS 2 double\n"
            "0.1 -0.0025 0.3333333333333333\n1e-300 7 -0\nVERTICES 2 4\n1 0\n1 1\nPOINT_DATA 2\n"
            "SCALARS radius_m double 1\nLOOKUP_TABLE default\n0.003\n0.0025\n"
            "VECTORS velocity_m_s double\n1 2 3\n-4 5 -6\n"
            "SCALARS contacts int 1\nLOOKUP_TABLE default\n3\n0\n");
}

TEST(Vtk, PvdNamesEveryFrameWithItsTime) {
  EXPECT_EQ(pvd_text({{0.5, "a.vtp"}, {1.25, "b.vtp"}}),
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n"
            "<DataSet timestep=\"0.5\" part=\"0\" file=\"a.vtp\"/>\n"
            "<DataSet timestep=\"1.25\" part=\"0\" file=\"b.vtp\"/>\n</Collection>\n</VTKFile>\n");
}

TEST(Vtk, MismatchedFieldIsALogicError) {
  PointCloud c = two_points();
  c.add_scalar("short", {1.0});
  std::ostringstream out;
  EXPECT_THROW(write_vtp(out, c), std::logic_error);
}

}  // namespace
}  // namespace silo::io
