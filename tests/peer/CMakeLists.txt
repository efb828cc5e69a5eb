silo_add_test(test_peer SOURCES test_liggghts.cpp LIBS silo::peer silo::cli nlohmann_json::nlohmann_json)
add_dependencies(test_peer silo)
