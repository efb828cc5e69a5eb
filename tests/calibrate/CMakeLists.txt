silo_add_test(test_calibrate SOURCES test_calibration.cpp LIBS silo::calibrate)
