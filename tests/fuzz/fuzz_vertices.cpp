// libFuzzer harness: silo.vertices, the polygon reader
// (geometry::parse_vertex_list) and the section's validation and derived
// quantities (SiloSection::from_vertices).

#include "fuzz_contract.hpp"
#include "silo/geometry/shapes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return silo::fuzz::refusal_is_fine([&] {
    const std::string key = "silo.vertices (fuzz)";
    const auto s = silo::geometry::SiloSection::from_vertices(
        silo::geometry::parse_vertex_list(silo::fuzz::as_text(data, size), key), key);
    const silo::Vec2 c = s.central_point();
    (void)s.contains(c);
    (void)s.distance_to_wall_m(c);
    (void)s.hydraulic_radius_m();
  });
}
