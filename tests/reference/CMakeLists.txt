silo_add_test(test_reference
  SOURCES test_janssen.cpp test_en1991.cpp test_en1991_hopper.cpp test_janssen_fit.cpp
  LIBS silo::reference)
