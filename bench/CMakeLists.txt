# Benchmarks (not tests): bench/run runs them and prints a stable table.
add_executable(bench_fluid bench_fluid.c)
target_link_libraries(bench_fluid PRIVATE selm_integrators)
add_executable(bench_noise bench_noise.c)
target_link_libraries(bench_noise PRIVATE selm_integrators)
add_executable(bench_structures bench_structures.c)
target_link_libraries(bench_structures PRIVATE selm_integrators)
add_executable(bench_regimes bench_regimes.c)
target_link_libraries(bench_regimes PRIVATE selm_integrators)
