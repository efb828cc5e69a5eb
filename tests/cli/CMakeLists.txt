# Runs the real binary: exit status and messages are the contract.
silo_add_test(test_cli SOURCES test_cli.cpp test_validity.cpp test_ca_keys.cpp test_calibrate_cli.cpp test_compare_cli.cpp test_help.cpp test_bad_inputs.cpp test_faults.cpp test_edges.cpp LIBS silo::common silo::io)
add_dependencies(test_cli silo)
# Every command with --threads on 1, 2 and 3 threads: the same files. Its own
# executable, so that tools/tsan.sh builds it without the rest of the CLI's.
silo_add_test(test_cli_threads SOURCES test_threads_cli.cpp LIBS silo::common silo::io nlohmann_json::nlohmann_json)
add_dependencies(test_cli_threads silo)
# The install rules: the installed binary finds its plot script.
add_test(NAME CliInstall.InstalledSiloPlots
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_test
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_plots.cmake)
set_tests_properties(CliInstall.InstalledSiloPlots PROPERTIES TIMEOUT 120)
# tools/compare_report.py on a small compare (tests/tools/test_compare_report.sh).
add_test(NAME CompareReport.PageOfASmallCompare
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/test_compare_report.sh ${CMAKE_CURRENT_BINARY_DIR}/report_test
  $<TARGET_FILE:silo>)
set_tests_properties(CompareReport.PageOfASmallCompare PROPERTIES TIMEOUT 300)
# tools/beverloo_fit.py on made-up summaries (tests/tools/test_beverloo_fit.sh).
add_test(NAME BeverlooFit.RecoversTheLawsConstants
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/test_beverloo_fit.sh ${CMAKE_CURRENT_BINARY_DIR}/beverloo_test)
set_tests_properties(BeverlooFit.RecoversTheLawsConstants PROPERTIES TIMEOUT 120)
