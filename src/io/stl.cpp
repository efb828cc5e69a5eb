#include "silo/io/stl.hpp"

#include <cstdio>
#include <sstream>

#include "silo/common/error.hpp"

namespace silo::io {

namespace {

void put(std::ostream& out, const char* word, const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %.17g %.17g %.17g\n", word, v.x(), v.y(), v.z());
  out << buf;
}

}  // namespace

void write_stl(std::ostream& out, const std::string& solid_name,
               const std::vector<geometry::Triangle>& mesh) {
  out << "solid " << solid_name << "\n";
  for (const geometry::Triangle& t : mesh) {
    put(out, "  facet normal", t.normal());
    out << "    outer loop\n";
    for (const Vec3* v : {&t.a, &t.b, &t.c}) put(out, "      vertex", *v);
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << solid_name << "\n";
}

std::vector<geometry::Triangle> read_stl(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::vector<geometry::Triangle> mesh;
  std::string line;
  int number = 0;
  Vec3 v[3];
  int vertices = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word) || word != "vertex") continue;
    double x, y, z;
    if (!(words >> x >> y >> z) || vertices == 3)
      throw InputError(what + ":" + std::to_string(number) + ": not an STL vertex line: " + line);
    v[vertices++] = Vec3(x, y, z);
    if (vertices == 3) {
      mesh.push_back({v[0], v[1], v[2]});
      vertices = 0;
    }
  }
  if (vertices != 0)
    throw InputError(what + ": ends inside a facet (" + std::to_string(vertices) + " vertices)");
  return mesh;
}

}  // namespace silo::io
