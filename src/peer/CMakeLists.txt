# LIGGGHTS as the DEM of silos beyond the compact core (issue 21): the deck
# that `silo export liggghts` writes and the dumps that `silo import
# liggghts` measures with the DEM's own band code. No CGAL here: the meshes
# come from geometry's surfaces.
add_library(silo_peer
  liggghts_deck.cpp
  liggghts_dump.cpp
  liggghts_bed.cpp
  liggghts_result.cpp)
add_library(silo::peer ALIAS silo_peer)
target_link_libraries(silo_peer PUBLIC silo::io silo::dem silo::geometry)
