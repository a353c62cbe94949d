# Google Benchmark programs: figures for benchmarks/README.md, not pass/fail.
function(dampsel_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dampsel_core benchmark::benchmark)
endfunction()

dampsel_add_benchmark(control_benchmark control_benchmark.cpp)
