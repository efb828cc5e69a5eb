add_library(silo_io
  config_keys.cpp
  config_readers.cpp
  config.cpp
  input_ranges.cpp
  output.cpp
  checkpoint.cpp
  vtk.cpp
  references.cpp
  summary.cpp
  run_result.cpp
  ca_result.cpp
  deposit_result.cpp
  dem_result.cpp
  dem_discharge.cpp
  comparison.cpp
  janssen_result.cpp
  ca_config.cpp
  footprint.cpp
  dem_config.cpp
  deposit_config.cpp
  element_config.cpp
  stl.cpp)
add_library(silo::io ALIAS silo_io)
target_link_libraries(silo_io PUBLIC silo::common silo::geometry silo::material silo::reference silo::ca silo::dem silo::element silo::deposit
  nlohmann_json::nlohmann_json)
