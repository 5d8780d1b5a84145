// bench_stereo.cpp - (being written)
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
