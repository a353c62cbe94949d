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
