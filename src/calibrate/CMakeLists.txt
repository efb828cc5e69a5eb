# The CA calibrated against a reference profile: composes the automaton, no other model.
add_library(silo_calibrate calibration.cpp)
add_library(silo::calibrate ALIAS silo_calibrate)
target_link_libraries(silo_calibrate PUBLIC silo::ca silo::geometry)
