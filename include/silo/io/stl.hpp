#pragma once
// ASCII STL of a triangle mesh (geometry/surfaces.hpp), as LIGGGHTS' `fix
// mesh/surface` reads it: one facet a triangle, its normal and three
// vertices, every number with 17 significant digits so that a mesh read
// back is the mesh written, to the bit.

#include <ostream>
#include <string>
#include <vector>

#include "silo/geometry/surfaces.hpp"

namespace silo::io {

void write_stl(std::ostream& out, const std::string& solid_name, const std::vector<geometry::Triangle>& mesh);

// The facets of an ASCII STL text (for tests and for `silo import`): throws
// InputError naming `what` and the line on a text that is not one.
std::vector<geometry::Triangle> read_stl(const std::string& text, const std::string& what);

}  // namespace silo::io
