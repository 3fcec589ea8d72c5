find_package(benchmark REQUIRED)
add_executable(bench_engines bench_engines.cpp)
target_link_libraries(bench_engines PRIVATE granref_lib benchmark::benchmark)
# The tangential law with doubles against Eigen fixed-size vectors (docs/performance.md).
add_executable(bench_tangential bench_tangential.cpp)
target_link_libraries(bench_tangential PRIVATE granref_lib benchmark::benchmark Eigen3::Eigen)
set_target_properties(bench_tangential PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
