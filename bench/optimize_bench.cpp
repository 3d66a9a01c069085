// One optimization of (alpha, beta, Delta) (lattice representative, default options), on 1
// and 2 threads, over SNR {0, 10, 20, 30, 40} dB x P_X/P_Z {0, 10, 20, 30} dB. Run:
//   ./build/bench/bench_optimize --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "modjscc/optimize/encoder_search.hpp"
#include "modjscc/optimize/scalar_mapping.hpp"
#include "modjscc/optimize/steady_state.hpp"

namespace {

// args: SNR dB, P_X/P_Z dB, threads
void BM_Optimize(benchmark::State& state) {
  const auto setting =
      modjscc::Setting::from_snr_db(1.0, modjscc::from_db(-static_cast<double>(state.range(1))),
                                    static_cast<double>(state.range(0)));
  const int threads = static_cast<int>(state.range(2));
  omp_set_num_threads(threads);
  modjscc::optimize::EncoderSearchOptions options;
  options.parallel = threads > 1;
  modjscc::optimize::EncoderSearchResult result;
  for (auto _ : state) {
    result = modjscc::optimize::optimize_encoder(setting, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["evaluations"] = static_cast<double>(result.evaluations);
  state.SetLabel("sdr_db=" + std::to_string(modjscc::to_db(result.sdr)));
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int si_db : {0, 10, 20, 30})
      for (int snr_db : {0, 10, 20, 30, 40}) b->Args({snr_db, si_db, threads});
  b->ArgNames({"snr_db", "px_over_pz_db", "threads"});
  b->Unit(benchmark::kMillisecond);
  b->UseRealTime();
  b->Iterations(1);
}

BENCHMARK(BM_Optimize)->Apply(arguments);

// `modjscc bounds` on the paper's Fig. 3 setup: the jointly optimized modulo steady state with
// the fixed-correlation SI model (arg 0, rho_c = 0.9) or the sensor-noise one (arg 1,
// sigma_Z^2 = 1/8), on 2 threads.
void BM_Fig3Bounds(benchmark::State& state) {
  omp_set_num_threads(2);
  const modjscc::ControlSetup fig3(2.0, 1.0, modjscc::from_db(6.0), 5.0, 1.0);
  const modjscc::SiModel si = state.range(0) == 0 ? modjscc::SiModel::correlation(0.9)
                                                  : modjscc::SiModel::sensor_noise(0.125);
  for (auto _ : state) {
    auto result = modjscc::optimize::optimal_modulo_steady_state(fig3, si);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_Fig3Bounds)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// `modjscc ceiling` (best_scalar_mapping, default options) on 2 threads at the five settings of
// docs/ceiling.md: (P_Z/P_X as 1/arg1 in thousandths, SNR dB) = 1/9 at 10 and 20 dB, rho_c = 0.9
// (P_Z/P_X = 0.19/0.81) at 10 dB, 0.05 at 13 dB, 0.02 at 27 dB. Run:
//   ./build/bench/bench_optimize --benchmark_filter=Ceiling --benchmark_repetitions=3
void BM_Ceiling(benchmark::State& state) {
  omp_set_num_threads(2);
  const double ratios[] = {1.0 / 9, 1.0 / 9, 0.19 / 0.81, 0.05, 0.02};
  const double snr_db[] = {10, 20, 10, 13, 27};
  const auto k = static_cast<std::size_t>(state.range(0));
  const auto setting = modjscc::Setting::from_snr_db(1.0, ratios[k], snr_db[k]);
  modjscc::optimize::ScalarMappingResult result;
  for (auto _ : state) {
    result = modjscc::optimize::best_scalar_mapping(setting);
    benchmark::DoNotOptimize(result);
  }
  state.counters["pieces"] = static_cast<double>(result.encoder.pieces().size());
  state.SetLabel("snr_db=" + std::to_string(snr_db[k]) + " pz/px=" + std::to_string(ratios[k]) +
                 " ceiling_db=" + std::to_string(modjscc::to_db(result.sdr)) +
                 " gap_db=" + std::to_string(modjscc::to_db(result.sdr / result.sdr_modulo())));
}
BENCHMARK(BM_Ceiling)->DenseRange(0, 4)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
