# Element tests (issue 22): the DEM's own grains in a box of moving planes,
# loaded as a laboratory sample (oedometer, triaxial). Composes the DEM core.
add_library(silo_element params.cpp box.cpp oedometer.cpp triaxial.cpp wave.cpp)
add_library(silo::element ALIAS silo_element)
target_link_libraries(silo_element PUBLIC silo::dem)
