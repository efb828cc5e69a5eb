# The only module that sees CGAL: its headers are slow to compile, so they stay
# in these sources and nothing public includes them.
add_library(silo_geometry
  silo_section.cpp
  shapes.cpp
  silo_geometry.cpp
  inscribed_circle.cpp
  surfaces.cpp)
add_library(silo::geometry ALIAS silo_geometry)
target_link_libraries(silo_geometry PUBLIC silo::common PRIVATE CGAL::CGAL)
