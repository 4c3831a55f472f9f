// Recording reader and decay fit benchmarks. Goal: a 10-million-row file loads in a
// worker without freezing the window; here, rows per second of the processed and raw readers on
// an in-memory file of 1 million rows (a 10-million-row file takes ten times as long), and one
// fit of a 5 s, 200 Hz window.
#include <benchmark/benchmark.h>

#include <cmath>
#include <sstream>

#include "rrw/decay_fit.hpp"
#include "rrw/gaussian_noise.hpp"
#include "rrw/recording_readers.hpp"

namespace {

constexpr int kRows = 1'000'000;

const std::string& processedText() {
  static const std::string text = [] {
    std::string s = "t [s],x [ft],yaw [rad],warp [rad]\n";
    char line[96];
    for (int i = 0; i < kRows; ++i) {
      const double t = i * 0.005;
      std::snprintf(line, sizeof line, "%.3f,%.9g,%.9g,%.9g\n", t, 0.011 * std::sin(11 * t),
                    6e-4 * std::cos(11 * t), 6e-3 * std::sin(11 * t + 1));
      s += line;
    }
    return s;
  }();
  return text;
}

const std::string& rawText() {
  static const std::string text = [] {
    std::string s = "t,a,b,c,d\n";
    char line[96];
    for (int i = 0; i < kRows; ++i) {
      const double t = i * 0.005;
      std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.4f,%.4f\n", t, 5 + std::sin(t),
                    5 + std::cos(t), 5 - std::sin(t), 5 + 0.1 * std::sin(t));
      s += line;
    }
    return s;
  }();
  return text;
}

void BM_ReadProcessed1MRows(benchmark::State& state) {
  const std::string& text = processedText();
  for (auto _ : state) {
    std::istringstream in(text);
    benchmark::DoNotOptimize(rrw::readProcessedRecording(in, "bench", {}, text.size()));
  }
  state.SetItemsProcessed(state.iterations() * kRows);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ReadProcessed1MRows)->Unit(benchmark::kMillisecond);

void BM_ReadRaw1MRows(benchmark::State& state) {
  const std::string& text = rawText();
  rrw::ImportProfile p;
  p.length_unit = "in";
  p.lateral_sensor_spacing = 10;
  p.sideframe_separation = 8.75;
  p.time_column = {"t", 0};
  p.sensor(rrw::Sensor::LateralFront) = {{"a", 0}, 0.05, 5, 1};
  p.sensor(rrw::Sensor::LateralRear) = {{"b", 0}, 0.05, 5, 1};
  p.sensor(rrw::Sensor::LongitudinalLeft) = {{"c", 0}, 0.05, 5, -1};
  p.sensor(rrw::Sensor::LongitudinalRight) = {{"d", 0}, 0.05, 5, 1};
  for (auto _ : state) {
    std::istringstream in(text);
    benchmark::DoNotOptimize(rrw::readRawRecording(in, "bench", p, {}, text.size()));
  }
  state.SetItemsProcessed(state.iterations() * kRows);
}
BENCHMARK(BM_ReadRaw1MRows)->Unit(benchmark::kMillisecond);

void BM_DecayFit5s200Hz(benchmark::State& state) {
  std::vector<double> t, y;
  rrw::GaussianNoise g(1);
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * 0.005);
    y.push_back(3.35e-3 * std::exp(-0.87 * t.back()) * std::sin(11.32 * t.back() - 1.7) +
                2e-5 * g());
  }
  for (auto _ : state) benchmark::DoNotOptimize(rrw::fitDecayingSinusoid(t, y));
}
BENCHMARK(BM_DecayFit5s200Hz)->Unit(benchmark::kMicrosecond);

}  // namespace
