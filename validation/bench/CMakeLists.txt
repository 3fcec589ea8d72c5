find_package(benchmark REQUIRED)
add_executable(bench_engines bench_engines.cpp)
target_link_libraries(bench_engines PRIVATE granref_lib benchmark::benchmark)
