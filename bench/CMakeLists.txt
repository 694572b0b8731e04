# Throughput benchmarks (Google Benchmark); they never gate CI on absolute time.
add_executable(relsph_bench relsph_bench.cpp)
target_link_libraries(relsph_bench PRIVATE relsph::solver benchmark::benchmark relsph_warnings)
target_compile_definitions(relsph_bench PRIVATE RELSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/verification/scenes")
# Each benchmark family's smallest size, with a short minimum time: a benchmark whose set-up no
# longer runs (a scene override the scene now refuses, a state that breaks down) fails a test.
add_test(NAME bench.smallest_sizes
         COMMAND relsph_bench "--benchmark_filter=/(256|32|1000)(/|$)")
set_tests_properties(bench.smallest_sizes PROPERTIES LABELS verification TIMEOUT 300
                     ENVIRONMENT RELSPH_BENCH_MIN_TIME=0.01)
