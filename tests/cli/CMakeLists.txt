# Runs the real binary: exit status and messages are the contract.
silo_add_test(test_cli SOURCES test_cli.cpp test_validity.cpp test_ca_keys.cpp LIBS silo::common)
add_dependencies(test_cli silo)
