# Physics of the deposition (test_deposit.cpp: rests, packing, profile;
# test_deposit_forces.cpp: back-propagated forces and split rules) and the
# `silo deposit` contract through the real binary (test_deposit_cli.cpp).
silo_add_test(test_deposit SOURCES test_deposit.cpp test_deposit_forces.cpp test_deposit_cli.cpp
  LIBS silo::deposit silo::ca silo::io nlohmann_json::nlohmann_json)
add_dependencies(test_deposit silo)
