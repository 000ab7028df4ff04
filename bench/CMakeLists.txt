# All benchmarks in one executable: `make bench` runs it.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(foglab_bench ${bench_sources})
target_link_libraries(foglab_bench PRIVATE foglab::loop benchmark::benchmark benchmark::benchmark_main)
foglab_target_options(foglab_bench)
target_link_libraries(foglab_bench PRIVATE foglab::analysis foglab::io foglab::report fmt::fmt)
