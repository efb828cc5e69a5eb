# One test executable per module, mirroring src/. Each registers its cases
# with gtest_discover_tests so ctest lists every physics check by name,
# labelled with the executable's name (ctest -L test_dem: tools/tsan.sh).
function(silo_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main silo_warnings)
  target_compile_definitions(${name} PRIVATE SILO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SILO_BINARY="$<TARGET_FILE:silo>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS ${name})
endfunction()

add_subdirectory(geometry)
add_subdirectory(material)
add_subdirectory(reference)
add_subdirectory(ca)
add_subdirectory(calibrate)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(dem)
add_subdirectory(element)
add_subdirectory(deposit)
add_subdirectory(peer)
