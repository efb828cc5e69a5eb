silo_add_test(test_io SOURCES test_config.cpp test_output.cpp test_references.cpp test_vtk.cpp test_run_result.cpp test_stl.cpp LIBS silo::io)
