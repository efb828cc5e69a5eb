# libFuzzer harnesses (docs/reliability.md). With SILO_FUZZ (clang only,
# tools/fuzz.sh) each is a fuzzer; with the tests, each is linked to
# replay_main.cpp and replays its seed and regression corpora in ctest.
# The polygon reader needs the geometry module only.
set(fuzz_libs_vertices silo::geometry)
foreach(h ini set radii)
  set(fuzz_libs_${h} silo::cli)
endforeach()
foreach(h ini set vertices radii)
  if(SILO_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.cpp)
    target_link_libraries(fuzz_${h} PRIVATE ${fuzz_libs_${h}} silo_warnings)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  endif()
  if(SILO_BUILD_TESTS)
    add_executable(fuzz_replay_${h} fuzz_${h}.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${h} PRIVATE ${fuzz_libs_${h}} silo_warnings)
    add_test(NAME FuzzReplay.${h} COMMAND fuzz_replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h}
      ${CMAKE_CURRENT_SOURCE_DIR}/regression/${h})
    set_tests_properties(FuzzReplay.${h} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
