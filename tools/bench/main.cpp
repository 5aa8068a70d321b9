// osmag-bench: every benchmark of the project (one file per module in tools/bench/).
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
