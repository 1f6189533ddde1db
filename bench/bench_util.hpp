// Shared by the benchmark programs.
#pragma once

#include <benchmark/benchmark.h>
#include <sys/resource.h>

namespace dmptk_bench {

// Minor page faults so far. On this kind of VM a first touch of fresh memory is
// expensive (and glibc gives a heap top above 128 KiB back between iterations),
// so faults per iteration explain differences between variants.
inline long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

inline void count_faults(benchmark::State& state, long before) {
  if (state.iterations() > 0)
    state.counters["faults"] =
        static_cast<double>(minor_faults() - before) / static_cast<double>(state.iterations());
}

}  // namespace dmptk_bench
