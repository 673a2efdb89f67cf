# Google Benchmark micro-benchmarks (not run by ctest: speed is measured, never asserted).
find_package(benchmark REQUIRED)
add_executable(benchForceTerms ForceTermsBenchmark.cpp)
target_link_libraries(benchForceTerms PRIVATE sphCore benchmark::benchmark)
target_include_directories(benchForceTerms PRIVATE ${PROJECT_SOURCE_DIR}/tests)   # tests/support
