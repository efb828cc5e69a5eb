add_library(silo_reference
  janssen.cpp
  en1991.cpp
  en1991_hopper.cpp
  janssen_fit.cpp)
add_library(silo::reference ALIAS silo_reference)
target_link_libraries(silo_reference PUBLIC silo::common)
