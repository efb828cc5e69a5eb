// The STL text of a silo's surfaces reads back as the same triangles, to
// the bit, with each facet's normal the triangle's own.
#include <gtest/gtest.h>

#include <sstream>

#include "silo/common/error.hpp"
#include "silo/geometry/shapes.hpp"
#include "silo/io/stl.hpp"

namespace silo::io {
namespace {

TEST(Stl, SurfacesReadBackToTheBit) {
  geometry::SiloGeometry g{geometry::make_hexagon(0.3), 0.5};
  g.outlet = {geometry::OutletShape::circle, 0.05, 0.0, {0.01, -0.02}};
  geometry::validate(g);
  const geometry::SiloSurfaces s = geometry::silo_surfaces(g);
  std::ostringstream out;
  write_stl(out, "floor", s.floor);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("solid floor\n", 0), 0u);
  EXPECT_NE(text.find("endsolid floor\n"), std::string::npos);
  const std::vector<geometry::Triangle> back = read_stl(text, "floor.stl");
  ASSERT_EQ(back.size(), s.floor.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].a, s.floor[i].a);
    EXPECT_EQ(back[i].b, s.floor[i].b);
    EXPECT_EQ(back[i].c, s.floor[i].c);
  }
  // Each "facet normal" line is the triangle's unit normal (up, for a floor).
  std::istringstream in(text);
  std::string word;
  int normals = 0;
  while (in >> word)
    if (word == "normal") {
      double x, y, z;
      in >> x >> y >> z;
      EXPECT_NEAR(z, 1.0, 1e-12);
      ++normals;
    }
  EXPECT_EQ(normals, static_cast<int>(s.floor.size()));
}

TEST(Stl, AFacetCutShortIsRefusedNamingTheFile) {
  const std::string text = "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n";
  try {
    read_stl(text, "walls.stl");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("walls.stl: ends inside a facet (2 vertices)"), std::string::npos);
  }
  EXPECT_THROW(read_stl("vertex 1 2\n", "w.stl"), InputError);
}

}  // namespace
}  // namespace silo::io
