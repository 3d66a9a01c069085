// The per-sample piecewise-affine code: the sensor applies the map to x / sqrt(P_enc), the
// controller's decode is the modulo controller's on modulo maps, its mean squared error over
// Monte Carlo samples is the SDR engine's distortion within a stated confidence interval, and
// neither call allocates once warm (global operator new counted).

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/simulate/modulo_codec.hpp"
#include "modjscc/simulate/piecewise_codec.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

using modjscc::ModuloEncoder;
using modjscc::PiecewiseAffineEncoder;
using modjscc::simulate::PiecewiseController;
using modjscc::simulate::PiecewiseSensor;

// An odd sawtooth whose cells have their own slopes: no modulo encoder.
PiecewiseAffineEncoder sloped_sawtooth() {
  return PiecewiseAffineEncoder({-1.7, -0.6, 0.6, 1.7}, {2.9, 1.1, 0.0, -1.1, -2.9},
                                {1.9, 1.6, 1.4, 1.6, 1.9});
}

TEST(PiecewiseCodec, OnAModuloMapItIsTheModuloCode) {
  const ModuloEncoder modulo(0.2, 1.5, 1.3);
  const PiecewiseSensor sensor(PiecewiseAffineEncoder::from_modulo(modulo));
  const PiecewiseController controller(PiecewiseAffineEncoder::from_modulo(modulo), 50.0);
  const modjscc::simulate::ModuloSensor modulo_sensor(modulo);
  const modjscc::simulate::ModuloController modulo_controller(modulo, 50.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 200; ++k) {
    const double p_enc = std::exp(normal(rng)), x = 2 * normal(rng) * std::sqrt(p_enc);
    EXPECT_DOUBLE_EQ(sensor.encode(x, p_enc), modulo_sensor.encode(x, p_enc));
    const double b = sensor.encode(x, p_enc) + 0.1 * normal(rng), y = x + 0.3 * normal(rng);
    const double mean = 0.3 * normal(rng), variance = 2 * p_enc;
    const double got = controller.decode(b, y, mean, variance, 0.09, p_enc);
    const double expected = modulo_controller.decode(b, y, mean, variance, 0.09, p_enc);
    EXPECT_NEAR(got, expected, 1e-12 * (1 + std::abs(expected))) << "sample " << k;
  }
}

TEST(PiecewiseCodec, MonteCarloErrorIsTheEnginesDistortion) {
  // X ~ N(0, 1), Y = X + Z, B = f(X) + N: the sample mean of (X - decode)^2 over n draws lies
  // within 4.5 standard errors (two-sided, 1 - 7e-6) of the engine's D.
  const double s2 = 0.1, snr = 100;
  const PiecewiseAffineEncoder map = sloped_sawtooth();
  const PiecewiseSensor sensor(map);
  const PiecewiseController controller(map, snr);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  const int n = 200000;
  double sum = 0, sum_squares = 0;
  for (int k = 0; k < n; ++k) {
    const double x = normal(rng);
    const double y = x + std::sqrt(s2) * normal(rng);
    const double b = sensor.encode(x, 1.0) + normal(rng) / std::sqrt(snr);
    const double e = x - controller.decode(b, y, 0.0, 1.0, s2, 1.0);
    sum += e * e;
    sum_squares += e * e * e * e;
  }
  const double mean = sum / n, standard_error = std::sqrt((sum_squares / n - mean * mean) / n);
  const double engine =
      modjscc::quadrature::sdr_piecewise(map, modjscc::Setting(1.0, s2, snr)).distortion;
  EXPECT_NEAR(mean, engine, 4.5 * standard_error) << "standard error " << standard_error;
}

TEST(PiecewiseCodec, NeitherCallAllocatesOnceWarm) {
  const PiecewiseSensor sensor(sloped_sawtooth());
  const PiecewiseController controller(sloped_sawtooth(), 20.0);
  double sink = controller.decode(0.3, 0.1, 0.0, 1.0, 0.2, 1.0);  // warms this thread's buffers
  const long before = allocations.load();
  for (int k = 0; k < 1000; ++k) {
    const double a = sensor.encode(0.001 * k - 0.5, 1.5);
    sink += controller.decode(a + 0.01, 0.002 * k - 1, 0.1, 1.2, 0.2, 1.5);
  }
  EXPECT_EQ(allocations.load(), before);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(PiecewiseCodec, BadInputIsRefusedNamingIt) {
  const PiecewiseSensor sensor(sloped_sawtooth());
  EXPECT_THROW(sensor.encode(1.0, 0.0), modjscc::invalid_parameter);
  EXPECT_THROW(sensor.encode(std::nan(""), 1.0), modjscc::invalid_parameter);
  EXPECT_THROW(PiecewiseController(sloped_sawtooth(), -1.0), modjscc::invalid_parameter);
  const PiecewiseController controller(sloped_sawtooth(), 20.0);
  EXPECT_THROW(controller.decode(0, 0, 0, -1, 0.2, 1), modjscc::invalid_parameter);
}

}  // namespace
