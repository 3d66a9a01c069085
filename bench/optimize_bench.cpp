// One optimization of (alpha, beta, Delta) (lattice representative, default options), on 1
// and 2 threads, over SNR {0, 10, 20, 30, 40} dB x P_X/P_Z {0, 10, 20, 30} dB. Run:
//   ./build/bench/bench_optimize --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "modjscc/optimize/encoder_search.hpp"

namespace {

// args: SNR dB, P_X/P_Z dB, threads
void BM_Optimize(benchmark::State& state) {
  const auto setting = modjscc::Setting::from_snr_db(
      1.0, modjscc::from_db(-static_cast<double>(state.range(1))),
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

}  // namespace

BENCHMARK_MAIN();
