#pragma once
// Grains for ParaView: one writer for every model's point data.
//
// A PointCloud is the points (sphere centres, m) and named fields per point
// (scalars or 3-vectors, floating or integer). Three forms:
//  * legacy VTK (ASCII POLYDATA, one VERTEX cell per point): deposit_grains.vtk;
//  * VTK XML PolyData (.vtp), the arrays as inline base64 binary (exact
//    doubles, a third of the ASCII size): one frame of a series;
//  * a ParaView collection (.pvd) naming the frames and their times: open it
//    and ParaView plays the series (PVD names XML files only, hence .vtp).
// In ParaView: Glyph filter, glyph type Sphere, scale by radius_m (factor 2:
// the sphere glyph has unit diameter).

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "silo/common/vec.hpp"

namespace silo::io {

struct PointField {
  std::string name;
  int components = 1;          // 1 or 3
  bool integer = false;        // written as Int32 (values must be whole numbers)
  std::vector<double> values;  // points x components, interleaved
};

struct PointCloud {
  std::vector<Vec3> points;
  std::vector<PointField> fields;

  void add_scalar(std::string name, std::vector<double> v, bool integer = false);
  void add_vector(std::string name, const std::vector<Vec3>& v);
};

void write_legacy_vtk(std::ostream& out, const PointCloud& cloud, const std::string& title);
void write_vtp(std::ostream& out, const PointCloud& cloud);

// (time s, file name relative to the .pvd) per frame, in order.
using PvdFrames = std::vector<std::pair<double, std::string>>;
std::string pvd_text(const PvdFrames& frames);

// RFC 4648 base64 (the encoding of VTK XML "binary" arrays).
std::string base64(const void* data, std::size_t bytes);

}  // namespace silo::io
