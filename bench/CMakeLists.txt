# Google Benchmark programs. Compare figures as ratios or instruction counts (valgrind --tool=callgrind), never as
# absolute times in tests: the test suite only smoke-runs them.
add_executable(statics_benchmark statics_benchmark.cpp)
target_include_directories(statics_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(statics_benchmark PRIVATE moorsim::moorsim benchmark::benchmark)
if(MOORSIM_BUILD_TESTS)
  add_test(NAME bench_smoke_statics COMMAND statics_benchmark --benchmark_min_time=0.001)
  set_tests_properties(bench_smoke_statics PROPERTIES LABELS "bench;nosan")
endif()
