# The command line. Boost.Program_options is linked here only (options.cpp).
# Everything but main() is a library, so that the fuzz harnesses (tests/fuzz)
# call the INI reader and the --set parser as the binary does.
add_library(silo_cli STATIC
  commands.cpp
  help.cpp
  options.cpp
  plot.cpp
  cmd_check.cpp
  cmd_janssen.cpp
  cmd_ca.cpp
  cmd_dem.cpp
  dem_outputs.cpp
  cmd_deposit.cpp
  cmd_calibrate.cpp
  cmd_compare.cpp
  cmd_peer.cpp
  cmd_element.cpp
  mpi_team.cpp)
add_library(silo::cli ALIAS silo_cli)
target_link_libraries(silo_cli PUBLIC silo::io silo::peer silo::calibrate PRIVATE Boost::program_options silo_warnings)
target_include_directories(silo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# -DSILO_MPI=ON: `mpirun -np P silo ensemble` shares the runs over the ranks
# (mpi_team.cpp). Off, the binary has no MPI in it.
if(SILO_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(silo_cli PUBLIC MPI::MPI_CXX)
  target_compile_definitions(silo_cli PUBLIC SILO_MPI=1)
endif()
add_executable(silo main.cpp)
target_link_libraries(silo PRIVATE silo::cli silo_warnings)
# The binary sits at build/<type>/bin/silo, where README and tools/ expect it.
set_target_properties(silo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# output.plot's script, relative to the directory above bin/: the build tree
# and an install share this layout, so silo finds the script from its own
# location, wherever the tree is copied or installed. configure_file copies it
# again whenever tools/plot_profile.py changes.
set(SILO_SHARE_DIR share/silo)
foreach(script plot_profile.py compare_report.py)
  configure_file(${PROJECT_SOURCE_DIR}/tools/${script} ${PROJECT_BINARY_DIR}/${SILO_SHARE_DIR}/${script} COPYONLY)
endforeach()
target_compile_definitions(silo PRIVATE SILO_VERSION="${PROJECT_VERSION}")
target_compile_definitions(silo_cli PRIVATE SILO_SHARE_DIR="${SILO_SHARE_DIR}")
install(TARGETS silo RUNTIME DESTINATION bin)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_profile.py ${PROJECT_SOURCE_DIR}/tools/compare_report.py
  DESTINATION ${SILO_SHARE_DIR})
