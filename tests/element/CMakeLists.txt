silo_add_test(test_element SOURCES test_planes.cpp test_element.cpp LIBS silo::element silo::dem_private)
target_include_directories(test_element PRIVATE ${PROJECT_SOURCE_DIR}/src/element ${PROJECT_SOURCE_DIR}/tests/dem)
