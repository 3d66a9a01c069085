// The closed loop's per-sample decoders and one Scheme 3 simulation at the paper's Fig. 3 setup
// (lambda 2, sigma_W^2 1, SNR 6 dB, q 5, r 1; SI correlation rho_c = 0.9; the centroid encoder
// alpha 0.75, beta -1.18, Delta 3.2). The simulation's threads come from OMP_NUM_THREADS. Run:
//   OMP_NUM_THREADS=1 ./build/bench/bench_simulate --benchmark_repetitions=3
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/simulate/closed_loop.hpp"
#include "modjscc/simulate/linear_codec.hpp"
#include "modjscc/simulate/modulo_codec.hpp"
#include "modjscc/simulate/random_streams.hpp"

namespace {

using modjscc::ModuloEncoder;
using modjscc::Representative;

const ModuloEncoder paper_encoder(0.75, -1.18, 3.2, Representative::centroid);
// Scheme 3's decoder near steady state: prior N(0, P) of the innovation with P = 1.09, SI
// noise P_Z = P 0.19/0.81 (rho_c = 0.9), normalization P_enc = P.
constexpr double prior_variance = 1.0900532965;
const double pz = prior_variance * 0.19 / 0.81;
const double snr = std::pow(10.0, 0.6);

struct Observation {
  double b, y;
};

// 4096 (b, y) from the model, drawn before timing so that the loop measures only the decode.
template <class Encode>
std::vector<Observation> observations(Encode&& encode) {
  modjscc::simulate::RandomStream rng(1, 0, modjscc::simulate::Stream::channel);
  std::vector<Observation> out(4096);
  for (Observation& o : out) {
    const double x = std::sqrt(prior_variance) * rng.normal();
    o.y = x + std::sqrt(pz) * rng.normal();
    o.b = encode(x) + rng.normal() / std::sqrt(snr);
  }
  return out;
}

// Decodes per second of one scheme's controller, on samples its sensor encoded.
template <class Sensor, class Controller>
void decode_benchmark(benchmark::State& state, const Sensor& sensor, const Controller& controller) {
  const std::vector<Observation> samples =
      observations([&](double x) { return sensor.encode(x, prior_variance); });
  std::size_t i = 0;
  for (auto _ : state) {
    const Observation& o = samples[i++ & (samples.size() - 1)];
    benchmark::DoNotOptimize(controller.decode(o.b, o.y, 0.0, prior_variance, pz, prior_variance));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ModuloDecode(benchmark::State& state) {
  decode_benchmark(state, modjscc::simulate::ModuloSensor(paper_encoder),
                   modjscc::simulate::ModuloController(paper_encoder, snr));
}
BENCHMARK(BM_ModuloDecode);

void BM_LinearDecode(benchmark::State& state) {
  decode_benchmark(state, modjscc::simulate::LinearSensor(),
                   modjscc::simulate::LinearController(snr));
}
BENCHMARK(BM_LinearDecode);

// Scheme 3, 1024 runs of 100 steps (the paper's figures average 2^10 runs).
void BM_SimulateModulo(benchmark::State& state) {
  const modjscc::ControlSetup fig3(2.0, 1.0, snr, 5.0, 1.0);
  const modjscc::SiModel si = modjscc::SiModel::correlation(0.9);
  modjscc::simulate::SimulationOptions options;
  options.scheme = modjscc::simulate::Scheme::modulo;
  options.encoder = paper_encoder;
  options.runs = 1024;
  options.horizon = 100;
  modjscc::simulate::SimulationResult result;
  for (auto _ : state) {
    result = modjscc::simulate::simulate_closed_loop(fig3, si, options);
    // The pointer, not the cost: DoNotOptimize(double&) (constraint "+m,r" in benchmark 1.7.1)
    // left garbage in the double under GCC 12 (cf. google/benchmark#903).
    benchmark::DoNotOptimize(result.cost_mean.data());
  }
  state.SetItemsProcessed(state.iterations() * options.runs * options.horizon);
  state.SetLabel("cost=" + std::to_string(result.cost_mean.back()));
}
BENCHMARK(BM_SimulateModulo)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
