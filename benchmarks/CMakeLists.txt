# Google Benchmark programs: figures for benchmarks/README.md, not pass/fail.
function(dampsel_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
endfunction()

dampsel_add_benchmark(control_benchmark control_benchmark.cpp)
target_link_libraries(control_benchmark PRIVATE dampsel_verify)

dampsel_add_benchmark(catalogue_benchmark catalogue_benchmark.cpp)
target_link_libraries(catalogue_benchmark PRIVATE dampsel_cli dampsel_catalogue)
target_compile_definitions(catalogue_benchmark PRIVATE DAMPSEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dampsel_add_benchmark(ride_benchmark ride_benchmark.cpp)
target_link_libraries(ride_benchmark PRIVATE dampsel_ride)
dampsel_add_benchmark(rank_benchmark rank_benchmark.cpp)
target_link_libraries(rank_benchmark PRIVATE dampsel_cli dampsel_rank dampsel_catalogue)
target_compile_definitions(rank_benchmark PRIVATE DAMPSEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dampsel_add_benchmark(rig_benchmark rig_benchmark.cpp)
target_link_libraries(rig_benchmark PRIVATE dampsel_rig)

# Writes benchmarks/REPORT.md and REPORT.html from the programs' JSON results
# (tools/bench.sh).
add_executable(bench_report report_main.cpp)
target_link_libraries(bench_report PRIVATE dampsel_report)
# bench_report on a fixture: one target met (the exact path at 200 k/s), one
# missed (the ride evaluation at 4 M steps/s and 30 ms), the baseline ratio 5.
if(DAMPSEL_BUILD_TESTS)
  add_test(NAME bench_report.fixture
           COMMAND bench_report --targets ${CMAKE_CURRENT_SOURCE_DIR}/targets.json
                   --md ${CMAKE_CURRENT_BINARY_DIR}/fixture.md --html ${CMAKE_CURRENT_BINARY_DIR}/fixture.html
                   ${CMAKE_CURRENT_SOURCE_DIR}/testdata/results.json)
  set_tests_properties(bench_report.fixture PROPERTIES PASS_REGULAR_EXPRESSION "1 targets met, 1 not met")
  add_test(NAME bench_report.fixture_content
           COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/fixture.md)
  set_tests_properties(bench_report.fixture_content PROPERTIES DEPENDS bench_report.fixture
                       PASS_REGULAR_EXPRESSION "4 M steps/s \\| ≥ 5 M steps/s; < 25 ms \\| NOT MET \\| BM_RideSimulationLinear: 6 ms \\(× 5\\)")
endif()
