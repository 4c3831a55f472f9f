// Linear model benchmarks. Goal: the 1000-speed root locus in under 5 ms on one core.
#include <benchmark/benchmark.h>

#include "rrw/modal_analysis.hpp"
#include "rrw/presets.hpp"

namespace {

const rrw::Parameters& params() {
  static const rrw::Parameters p = rrw::thesisParameterSet().values;
  return p;
}

void BM_EigenAnalysisOneSpeed(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(rrw::analyseModes(params(), 6.05));
}
BENCHMARK(BM_EigenAnalysisOneSpeed)->Unit(benchmark::kMicrosecond);

void BM_RootLocus1000Speeds(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(rrw::rootLocus(params(), 0.3, 18.0, 1000));
}
BENCHMARK(BM_RootLocus1000Speeds)->Unit(benchmark::kMillisecond);

void BM_CriticalSpeedSearch(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(rrw::linearCriticalSpeed(params(), 0.3048, 30.48));
}
BENCHMARK(BM_CriticalSpeedSearch)->Unit(benchmark::kMillisecond);

}  // namespace
