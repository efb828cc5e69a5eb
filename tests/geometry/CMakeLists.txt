silo_add_test(test_geometry
  SOURCES test_silo_section.cpp test_shapes.cpp test_silo_geometry.cpp test_surfaces.cpp
  LIBS silo::geometry)
