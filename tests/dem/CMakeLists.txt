silo_add_test(test_dem SOURCES test_contact.cpp test_engine.cpp test_dem_cli.cpp test_checkpoint.cpp test_insertion.cpp test_repose.cpp test_discharge.cpp test_discharge_loads.cpp test_polydisperse.cpp LIBS silo::dem_private silo::io
  nlohmann_json::nlohmann_json)
add_dependencies(test_dem silo)
