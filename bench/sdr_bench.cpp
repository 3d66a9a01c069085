// One SDR evaluation at the default accuracy (1e-9), single thread and 2 threads, over
// SNR {0,...,40} dB x P_Z/P_X {1/9, 1} x two encoders. Run:
//   ./build/bench/bench_sdr --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace {

using modjscc::ModuloEncoder;
using modjscc::Setting;

// args: SNR dB, 1/(P_Z/P_X) (9 or 1), encoder (0: Delta 2.2, alpha 0, beta 1.6;
// 1: Delta 3.2, alpha 0.75, beta -1.18), threads
void BM_Sdr(benchmark::State& state) {
  const double snr_db = static_cast<double>(state.range(0));
  const double pz = 1.0 / static_cast<double>(state.range(1));
  const ModuloEncoder encoder =
      state.range(2) == 0 ? ModuloEncoder(0.0, 1.6, 2.2) : ModuloEncoder(0.75, -1.18, 3.2);
  const int threads = static_cast<int>(state.range(3));
  omp_set_num_threads(threads);
  modjscc::quadrature::SdrOptions options;
  options.parallel = threads > 1;
  const Setting setting = Setting::from_snr_db(1.0, pz, snr_db);
  for (auto _ : state) {
    auto result = modjscc::quadrature::sdr_modulo(encoder, setting, options);
    benchmark::DoNotOptimize(result);
  }
  state.SetLabel("sdr=" +
                 std::to_string(modjscc::quadrature::sdr_modulo(encoder, setting, options).sdr));
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int encoder : {0, 1})
      for (int inverse_pz : {9, 1})
        for (int snr_db : {0, 10, 20, 30, 40}) b->Args({snr_db, inverse_pz, encoder, threads});
  b->ArgNames({"snr_db", "px_over_pz", "encoder", "threads"});
  b->Unit(benchmark::kMillisecond);
  b->UseRealTime();
}

BENCHMARK(BM_Sdr)->Apply(arguments);

// The same encoders as piecewise-affine maps (sdr_piecewise), two threads: the general
// engine's cost against the modulo engine's. Args: SNR dB, 1/(P_Z/P_X), encoder.
void BM_SdrPiecewise(benchmark::State& state) {
  const double pz = 1.0 / static_cast<double>(state.range(1));
  const ModuloEncoder encoder =
      state.range(2) == 0 ? ModuloEncoder(0.0, 1.6, 2.2) : ModuloEncoder(0.75, -1.18, 3.2);
  const auto map = modjscc::PiecewiseAffineEncoder::from_modulo(encoder);
  omp_set_num_threads(2);
  const Setting setting = Setting::from_snr_db(1.0, pz, static_cast<double>(state.range(0)));
  for (auto _ : state) {
    auto result = modjscc::quadrature::sdr_piecewise(map, setting);
    benchmark::DoNotOptimize(result);
  }
  state.SetLabel("sdr=" + std::to_string(modjscc::quadrature::sdr_piecewise(map, setting).sdr));
}
BENCHMARK(BM_SdrPiecewise)
    ->ArgsProduct({{0, 20, 40}, {9, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
