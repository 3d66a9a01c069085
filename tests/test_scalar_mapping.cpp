// The ceiling search: its grid iteration, its fit, and the search as a whole. The whole search
// is checked for what it promises: never below the modulo optimum, power <= 1, and an SDR that
// is the exact one of the map reported (against an independent product-rule integral in the
// slow build), the same for any thread count. The fast build runs one setting, the slow one
// (MODJSCC_SLOW_TESTS) the five settings of docs/ceiling.md's table.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "map_fit.hpp"
#include "mapping_iteration.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/optimize/scalar_mapping.hpp"
#include "modjscc/optimize/sloped_family.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/quadrature/power.hpp"
#include "reference_piecewise.hpp"

#ifndef MODJSCC_SLOW_TESTS
#define MODJSCC_SLOW_TESTS 0
#endif

namespace {

using modjscc::ModuloEncoder;
using modjscc::PiecewiseAffineEncoder;
using modjscc::Setting;
namespace detail = modjscc::optimize::detail;

TEST(MapFit, RecoversAModuloMapFromItsSamples) {
  const ModuloEncoder modulo(0.3, 1.5, 1.1);
  detail::GridMap grid;
  grid.dx = 0.01;
  grid.values.assign(1201, 0.0);
  const detail::OddMap fit =
      detail::fit_odd_map(detail::sampled(PiecewiseAffineEncoder::from_modulo(modulo), grid), 64);
  // Cells 1..5 start below 6; those from 4.5 on join the one before.
  ASSERT_EQ(fit.pieces.size(), 4u);
  EXPECT_NEAR(fit.central_slope, 1.5, 1e-12);
  for (std::size_t k = 0; k < fit.pieces.size(); ++k) {
    const long cell = static_cast<long>(k) + 1;
    EXPECT_NEAR(fit.pieces[k].start, modulo.cell_lower(cell), 0.5 * grid.dx + 1e-12)
        << "piece " << k;
    EXPECT_NEAR(fit.pieces[k].slope, 1.5, 1e-9) << "piece " << k;
    EXPECT_NEAR(fit.pieces[k].offset, modulo.offset(cell), 1e-9) << "piece " << k;
  }
  // The odd map on the whole line mirrors its half bit for bit.
  const PiecewiseAffineEncoder whole = fit.encoder();
  detail::OddMap back;
  ASSERT_TRUE(detail::OddMap::from_encoder(whole, back));
  EXPECT_EQ(back.pieces.size(), fit.pieces.size());
}

TEST(MappingIteration, TheLinearMapIsAFixedPointAtLowSnr) {
  // With a linear encoder the posterior mean is linear and the encoder step's cost quadratic:
  // the linear map stays, and the grid's distortion is the linear scheme's.
  detail::IterationOptions options;
  for (double snr_db : {-10.0, 0.0})
    for (double s2 : {1.0, 10.0}) {
      detail::GridMap start = detail::source_grid(s2, options);
      for (std::size_t i = 0; i < start.values.size(); ++i) start.values[i] = start.x(i);
      const detail::IterationResult r =
          detail::iterate_mapping(start, s2, modjscc::from_db(snr_db), options);
      double worst = 0;
      for (std::size_t i = 0; i < start.values.size(); ++i)
        if (std::abs(start.x(i)) <= 2)
          worst = std::max(worst, std::abs(r.map.values[i] - start.x(i)));
      EXPECT_LT(worst, 2e-3) << snr_db << " dB, s2 " << s2;
      const double linear = 1 / modjscc::sdr_linear(Setting::from_snr_db(1, s2, snr_db));
      EXPECT_NEAR(r.distortion, linear, 1e-2 * linear) << snr_db << " dB, s2 " << s2;
    }
}

// The search at one setting, checked for its promises.
void expect_ceiling(const Setting& setting, bool independent) {
  const auto r = modjscc::optimize::best_scalar_mapping(setting);
  const std::string where = "SNR " + std::to_string(modjscc::to_db(setting.snr())) +
                            " dB, P_Z/P_X " + std::to_string(setting.si_noise_ratio());
  EXPECT_GE(r.sdr, r.sdr_modulo() * (1 - 1e-9)) << where;
  EXPECT_LE(r.sdr, modjscc::sdr_two_sided(setting)) << where;
  EXPECT_LE(r.power, 1.0) << where;
  EXPECT_GE(r.power, 1 - 1e-12) << where;
  EXPECT_EQ(modjscc::quadrature::encoder_power(r.encoder), r.power) << where;
  ASSERT_EQ(r.starts.size(), 4u);
  EXPECT_EQ(r.starts[0].name, "linear");
  EXPECT_EQ(r.starts[1].name, "modulo");
  // The starts' SDRs are evaluated to the polish's accuracy (1e-6).
  for (const auto& start : r.starts) EXPECT_LE(start.sdr, r.sdr * (1 + 2e-6)) << start.name;
  // The SDR is the exact one of the reported map.
  modjscc::quadrature::SdrOptions tight;
  tight.relative_tolerance = 1e-12;
  const double again = modjscc::quadrature::sdr_piecewise(r.encoder, setting, tight).sdr;
  EXPECT_NEAR(r.sdr, again, 1e-9 * again) << where;
  if (independent) {
    const double reference = 1 / modjscc::test::reference_distortion_product(
                                     r.encoder, setting.si_noise_ratio(), 1 / setting.snr());
    EXPECT_NEAR(r.sdr, reference, 1e-8 * reference) << where;
  }
}

TEST(BestScalarMapping, NeverBelowTheModuloOptimumAndExactForItsMap) {
  // rho_c = 0.9 at 10 dB in the fast build; docs/ceiling.md's five settings in the slow one.
  const double rho_9 = modjscc::si_noise_ratio_from_correlation(0.9);
  expect_ceiling(Setting::from_snr_db(1, rho_9, 10), MODJSCC_SLOW_TESTS);
  if (MODJSCC_SLOW_TESTS) {
    expect_ceiling(Setting::from_snr_db(1, 1.0 / 9, 10), false);
    expect_ceiling(Setting::from_snr_db(1, 1.0 / 9, 20), false);
    expect_ceiling(Setting::from_snr_db(1, 0.05, 13), false);
    expect_ceiling(Setting::from_snr_db(1, 0.02, 27), false);
  }
}

TEST(SlopedFamily, NeverBelowTheModuloOptimumAndExactForItsMap) {
  const Setting setting = Setting::from_snr_db(1, 1.0 / 9, 10);
  const auto r = modjscc::optimize::optimize_sloped(setting);
  EXPECT_GE(r.sdr, r.modulo.sdr * (1 - 1e-9));
  EXPECT_LE(r.power, 1.0);
  EXPECT_GE(r.power, 1 - 1e-12);
  ASSERT_EQ(r.slopes.size(), 4u);  // cells 0..3
  EXPECT_EQ(r.offsets[0], 0.0);
  // Equal cells: the map's pieces are the modulo optimum's cells.
  const auto& pieces = r.encoder.pieces();
  const std::size_t middle = pieces.size() / 2;
  EXPECT_NEAR(pieces[middle + 1].lower, 0.5 * r.delta, 1e-12 * r.delta);
  EXPECT_NEAR(pieces[middle + 2].lower, 1.5 * r.delta, 1e-12 * r.delta);
  EXPECT_NEAR(pieces[middle].upper - pieces[middle].lower, r.delta, 1e-12 * r.delta);
  modjscc::quadrature::SdrOptions tight;
  tight.relative_tolerance = 1e-12;
  const double again = modjscc::quadrature::sdr_piecewise(r.encoder, setting, tight).sdr;
  EXPECT_NEAR(r.sdr, again, 1e-9 * again);
}

TEST(CeilingTable, EveryShippedRowIsAboveBothModuloOptimaAndAdmissible) {
  std::ifstream in(std::string(MODJSCC_DATA_DIR) + "/ceiling_gap.csv");
  ASSERT_TRUE(in) << "data/ceiling_gap.csv";
  std::string line;
  std::map<std::string, std::size_t> column;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (column.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) column[cells[i]] = i;
      continue;
    }
    auto value = [&](const char* name) { return std::stod(cells.at(column.at(name))); };
    const std::string where = "SNR " + cells[0] + " dB, P_X/P_Z " + cells[1] + " dB";
    const double ceiling = value("sdr_ceiling");
    const double lattice = value("sdr_lattice"), centroid = value("sdr_centroid");
    EXPECT_GE(ceiling, std::max(lattice, centroid) * (1 - 1e-9)) << where;
    EXPECT_LE(ceiling, value("sdr_two_sided")) << where;
    EXPECT_LE(value("power"), 1.0) << where;
    EXPECT_NEAR(value("gap_lattice_db"), modjscc::to_db(ceiling / lattice), 1e-12) << where;
    EXPECT_NEAR(value("gap_centroid_db"), modjscc::to_db(ceiling / centroid), 1e-12) << where;
    ++rows;
  }
  EXPECT_EQ(rows, 9 * 7);  // SNR 0..40 x P_X/P_Z 0..30 dB in 5 dB steps
}

TEST(BestScalarMapping, TheSameForAnyThreadCount) {
  const Setting setting = Setting::from_snr_db(1, 1.0, 0);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = modjscc::optimize::best_scalar_mapping(setting);
  omp_set_num_threads(2);
  const auto two = modjscc::optimize::best_scalar_mapping(setting);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.sdr, two.sdr);
  EXPECT_EQ(one.best_start, two.best_start);
  ASSERT_EQ(one.encoder.pieces().size(), two.encoder.pieces().size());
  for (std::size_t j = 0; j < one.encoder.pieces().size(); ++j) {
    EXPECT_EQ(one.encoder.pieces()[j].offset, two.encoder.pieces()[j].offset);
    EXPECT_EQ(one.encoder.pieces()[j].slope, two.encoder.pieces()[j].slope);
  }
}

TEST(BestScalarMapping, BadOptionsAreRefusedNamingTheOption) {
  const Setting setting = Setting::from_snr_db(1, 0.1, 10);
  modjscc::optimize::ScalarMappingOptions options;
  options.max_pieces = 0;
  try {
    modjscc::optimize::best_scalar_mapping(setting, options);
    FAIL() << "max_pieces = 0 was accepted";
  } catch (const modjscc::invalid_parameter& e) {
    EXPECT_EQ(e.name(), "max_pieces");
  }
  options = {};
  options.grid_points = 1000;
  EXPECT_THROW(modjscc::optimize::best_scalar_mapping(setting, options),
               modjscc::invalid_parameter);
  options = {};
  options.polish_tolerance = 0;
  EXPECT_THROW(modjscc::optimize::best_scalar_mapping(setting, options),
               modjscc::invalid_parameter);
}

}  // namespace
