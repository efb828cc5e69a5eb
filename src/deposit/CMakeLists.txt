# Sequential deposition with rolling and back-propagated static forces
# (DESIGN §5). Plain C++/Eigen: no CGAL (the section's cached edges suffice),
# no Boost. The friction split is the CA's (silo::ca, split_rules.hpp).
add_library(silo_deposit
  depositor.cpp
  motion.cpp
  split.cpp
  forces.cpp
  analysis.cpp)
add_library(silo::deposit ALIAS silo_deposit)
target_link_libraries(silo_deposit PUBLIC silo::common silo::geometry silo::material PRIVATE silo::ca silo_warnings)
