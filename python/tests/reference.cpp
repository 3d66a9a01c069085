// Reference values for the Python module's bit-for-bit tests: calls the C++ library directly on
// a fixed list of inputs and prints inputs and results, one case per line, every double in
// C99 hexadecimal ("%a", exact). test_modjscc.py parses the lines, calls the Python functions
// on the same inputs and compares with ==.
//
// Line formats (fields separated by one space):
//   power REP alpha beta delta | E[A^2]
//   unit_power REP alpha beta delta | alpha beta delta
//   from_db db | ratio
//   posterior REP alpha beta delta snr_db b y prior_mean prior_variance pz p_enc
//       | mean variance log_evidence cells decode
//   modulo_encode REP alpha beta delta x p_enc | A
//   linear_encode x p_enc | A
//   linear_decode snr_db b y prior_mean prior_variance pz p_enc | decode filtered_variance
//   two_sided_encode x y prior_mean prior_variance pz | A
//   two_sided_decode snr_db b y prior_mean prior_variance pz | decode filtered_variance
//   table REP snr_db px_over_pz_db | alpha beta delta
//
// With arguments, a timing mode for python/bench_throughput.py, on exactly the samples the
// Python side decodes:
//   modjscc_python_reference time-decode FILE REP alpha beta delta snr_db prior_mean
//       prior_variance pz p_enc repeats
// FILE holds n doubles b then n doubles y (native byte order); prints the median and the best
// rate of the ModuloController::decode loop over them (samples per second) and the sum of the
// estimates.
//   modjscc_python_reference time-sdr FILE px pz alpha beta delta REP repeats
// FILE holds the snr_db of each point; the loop is the CLI's `sdr --input` work per point
// (setting, encoder, its power, the SDR at the default tolerance); prints the median and best
// rate (points per second) and the sum of the SDRs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/coefficient_table.hpp"
#include "modjscc/quadrature/posterior.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "modjscc/simulate/linear_codec.hpp"
#include "modjscc/simulate/modulo_codec.hpp"
#include "modjscc/simulate/random_streams.hpp"
#include "modjscc/simulate/two_sided_codec.hpp"

namespace {

using modjscc::ModuloEncoder;
using modjscc::Representative;

void print(const char* tag, const std::vector<double>& inputs, const std::vector<double>& outputs,
           const char* rep = nullptr) {
  std::printf("%s", tag);
  if (rep) std::printf(" %s", rep);
  for (double v : inputs) std::printf(" %a", v);
  std::printf(" |");
  for (double v : outputs) std::printf(" %a", v);
  std::printf("\n");
}

struct Code {
  double alpha, beta, delta;
  Representative rep;
};

// Encoders: the paper's Fig. 3 centroid encoder, a lattice optimum near 10 dB, a pure
// quantizer (beta = 0), a linear one (alpha = beta), Kochman-Zamir, a fine partition.
const Code codes[] = {
    {0.75, -1.18, 3.2, Representative::centroid}, {0.8, -1.15, 3.15, Representative::centroid},
    {0.0, 1.6, 2.2, Representative::lattice},     {1.0, 0.0, 1.5, Representative::lattice},
    {0.7, 0.7, 2.0, Representative::lattice},     {0.0, 1.05, 4.285714, Representative::lattice},
    {0.3, 2.5, 0.6, Representative::centroid},
};

std::vector<double> read_doubles(const char* path) {
  std::vector<double> data;
  std::FILE* file = std::fopen(path, "rb");
  if (!file) return data;
  double value;
  while (std::fread(&value, sizeof value, 1, file) == 1) data.push_back(value);
  std::fclose(file);
  return data;
}

// The median and the best of `rates`.
void print_rates(std::vector<double> rates, double checksum) {
  std::sort(rates.begin(), rates.end());
  std::printf("%.6e %.6e %a\n", rates[rates.size() / 2], rates.back(), checksum);
}

int time_sdr(int argc, char** argv) {
  if (argc != 10) {
    std::fprintf(stderr, "usage: %s time-sdr FILE px pz alpha beta delta REP repeats\n", argv[0]);
    return 2;
  }
  const std::vector<double> snr_db = read_doubles(argv[2]);
  auto number = [&](int i) { return std::strtod(argv[i], nullptr); };
  const double px = number(3), pz = number(4);
  const ModuloEncoder encoder(number(5), number(6), number(7),
                              modjscc::parse_representative(argv[8]));
  const int repeats = std::atoi(argv[9]);
  std::vector<double> rates;
  double sum = 0;
  for (int r = 0; r < repeats; ++r) {
    sum = 0;
    const auto start = std::chrono::steady_clock::now();
    for (double s : snr_db) {
      const modjscc::Setting setting = modjscc::Setting::from_snr_db(px, pz, s);
      volatile double power = modjscc::quadrature::encoder_power(encoder);
      (void)power;
      modjscc::quadrature::SdrOptions options;
      options.relative_tolerance = 1e-9;
      sum += modjscc::quadrature::sdr_modulo(encoder, setting, options).sdr;
    }
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    rates.push_back(static_cast<double>(snr_db.size()) / seconds.count());
  }
  print_rates(rates, sum);
  return 0;
}

int time_decode(int argc, char** argv) {
  if (argc != 13) {
    std::fprintf(stderr,
                 "usage: %s time-decode FILE REP alpha beta delta snr_db prior_mean "
                 "prior_variance pz p_enc repeats\n",
                 argv[0]);
    return 2;
  }
  const std::vector<double> data = read_doubles(argv[2]);
  const std::size_t n = data.size() / 2;
  const double* b = data.data();
  const double* y = data.data() + n;
  auto number = [&](int i) { return std::strtod(argv[i], nullptr); };
  const ModuloEncoder encoder(number(4), number(5), number(6),
                              modjscc::parse_representative(argv[3]));
  const modjscc::simulate::ModuloController controller(encoder, modjscc::from_db(number(7)));
  const double mu = number(8), v = number(9), pz = number(10), p_enc = number(11);
  const int repeats = std::atoi(argv[12]);
  std::vector<double> out(n), rates;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) out[i] = controller.decode(b[i], y[i], mu, v, pz, p_enc);
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    rates.push_back(static_cast<double>(n) / seconds.count());
  }
  double sum = 0;
  for (double e : out) sum += e;
  print_rates(rates, sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "time-decode") return time_decode(argc, argv);
  if (argc > 1 && std::string(argv[1]) == "time-sdr") return time_sdr(argc, argv);
  for (const Code& c : codes) {
    const char* rep = c.rep == Representative::lattice ? "lattice" : "centroid";
    const ModuloEncoder encoder(c.alpha, c.beta, c.delta, c.rep);
    print("power", {c.alpha, c.beta, c.delta}, {modjscc::quadrature::encoder_power(encoder)}, rep);
    if (c.alpha != 0 || c.beta != 0) {
      const ModuloEncoder unit = modjscc::quadrature::scaled_to_unit_power(encoder);
      print("unit_power", {c.alpha, c.beta, c.delta}, {unit.alpha(), unit.beta(), unit.delta()},
            rep);
    }
  }
  for (double db : {-10.0, 0.0, 0.1, 6.0, 10.0, 33.3})
    print("from_db", {db}, {modjscc::from_db(db)});

  // Posterior and the per-sample codecs at (b, y) drawn from the model.
  struct Setup {
    double snr_db, prior_mean, prior_variance, pz, p_enc;
  };
  const double P = 1.3;
  const Setup setups[] = {
      {6.0, 0.0, P, P * 0.19 / 0.81, P},  // the Fig. 3 setup (rho_c = 0.9)
      {10.0, 0.0, 1.0, 0.111111, 1.0},    // the README's sdr example
      {30.0, 0.4, 2.0, 0.05, 2.5},        // high SNR, a prior off the origin, P_enc != v
      {-3.0, -1.0, 0.7, 3.0, 0.5},        // low SNR, weak SI
  };
  modjscc::simulate::RandomStream rng(7, 0, modjscc::simulate::Stream::channel);
  for (const Code& c : codes) {
    const char* rep = c.rep == Representative::lattice ? "lattice" : "centroid";
    const ModuloEncoder encoder(c.alpha, c.beta, c.delta, c.rep);
    const modjscc::quadrature::ModuloPosterior posterior(encoder);
    const modjscc::simulate::ModuloSensor sensor(encoder);
    for (const Setup& s : setups) {
      const double snr = modjscc::from_db(s.snr_db);
      const modjscc::simulate::ModuloController controller(encoder, snr);
      for (int k = 0; k < 6; ++k) {
        const double x = s.prior_mean + std::sqrt(s.prior_variance) * rng.normal();
        const double y = x + std::sqrt(s.pz) * rng.normal();
        double b = sensor.encode(x, s.p_enc) + rng.normal() / std::sqrt(snr);
        if (k == 5) b += 7.5;  // an outlier far from every cell's image
        const auto m =
            posterior.moments({s.prior_mean, s.prior_variance, s.pz, s.p_enc, snr}, b, y);
        print("posterior",
              {c.alpha, c.beta, c.delta, s.snr_db, b, y, s.prior_mean, s.prior_variance, s.pz,
               s.p_enc},
              {m.mean, m.variance, m.log_evidence, static_cast<double>(m.cells),
               controller.decode(b, y, s.prior_mean, s.prior_variance, s.pz, s.p_enc)},
              rep);
        print("modulo_encode", {c.alpha, c.beta, c.delta, x, s.p_enc}, {sensor.encode(x, s.p_enc)},
              rep);
      }
    }
  }

  const modjscc::simulate::LinearSensor linear_sensor;
  const modjscc::simulate::TwoSidedSensor two_sided_sensor;
  for (const Setup& s : setups) {
    const double snr = modjscc::from_db(s.snr_db);
    const modjscc::simulate::LinearController linear(snr);
    const modjscc::simulate::TwoSidedController two_sided(snr);
    for (int k = 0; k < 4; ++k) {
      const double x = s.prior_mean + std::sqrt(s.prior_variance) * rng.normal();
      const double y = x + std::sqrt(s.pz) * rng.normal();
      const double a = linear_sensor.encode(x, s.p_enc);
      const double b = a + rng.normal() / std::sqrt(snr);
      print("linear_encode", {x, s.p_enc}, {a});
      print("linear_decode", {s.snr_db, b, y, s.prior_mean, s.prior_variance, s.pz, s.p_enc},
            {linear.decode(b, y, s.prior_mean, s.prior_variance, s.pz, s.p_enc),
             linear.filtered_variance(s.prior_variance, s.pz, s.p_enc)});
      const double a2 = two_sided_sensor.encode(x, y, s.prior_mean, s.prior_variance, s.pz);
      const double b2 = a2 + rng.normal() / std::sqrt(snr);
      print("two_sided_encode", {x, y, s.prior_mean, s.prior_variance, s.pz}, {a2});
      print("two_sided_decode", {s.snr_db, b2, y, s.prior_mean, s.prior_variance, s.pz},
            {two_sided.decode(b2, y, s.prior_mean, s.prior_variance, s.pz),
             two_sided.filtered_variance(s.prior_variance, s.pz)});
    }
  }

  for (Representative r : {Representative::lattice, Representative::centroid}) {
    const auto table = modjscc::optimize::CoefficientTable::shipped(r);
    const char* rep = r == Representative::lattice ? "lattice" : "centroid";
    const double points[][2] = {{6.0, 6.3},   {10.0, 9.54}, {0.5, -3.25}, {20.0, 10.0},
                                {13.7, 21.2}, {-5.0, 0.0},  {33.3, 2.2},  {6.0, 0.0}};
    for (const auto& p : points) {
      const ModuloEncoder e = table.at(p[0], p[1]);
      print("table", {p[0], p[1]}, {e.alpha(), e.beta(), e.delta()}, rep);
    }
  }
  return 0;
}
