# The command line. Boost.Program_options is linked here only (options.cpp).
add_executable(silo
  main.cpp
  commands.cpp
  options.cpp
  cmd_check.cpp
  cmd_janssen.cpp
  cmd_ca.cpp
  cmd_dem.cpp
  dem_outputs.cpp
  cmd_deposit.cpp
  cmd_calibrate.cpp)
target_link_libraries(silo PRIVATE silo::io silo::calibrate Boost::program_options silo_warnings)
target_compile_definitions(silo PRIVATE SILO_VERSION="${PROJECT_VERSION}"
  SILO_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# The binary sits at build/<type>/bin/silo, where README and tools/ expect it.
set_target_properties(silo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
