// bench_track.cpp - (being written)
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
