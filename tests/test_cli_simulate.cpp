// `modjscc simulate` and `modjscc reproduce fig3|fig4|fig5`, run as a user would: output shapes,
// the same bytes for any thread count, the published levels, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using modjscc::test::CliRun;
using modjscc::test::expect_usage_error;
using modjscc::test::json_keys;
using modjscc::test::lines;
using modjscc::test::read_file;
using modjscc::test::run_cli;
using modjscc::test::run_cli_until_killed;

// The number after `"key":` in a one-line JSON object.
double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 3));
}

// The comma-separated fields of the line of `csv` that starts with `prefix`.
std::vector<std::string> row_starting(const std::string& csv, const std::string& prefix) {
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    return fields;
  }
  return {};
}

TEST(CliSimulate, ControlWeightRangeSetsTheSensorsGainsAndSaysSo) {
  // docs/paper-differences.md: r' in [q/3, 3q] = [5/3, 15] gives L' in [1.5486, 1.7321], worst case
  // first.
  const CliRun r = run_cli(
      "simulate --scheme uncertain --encoder linear --control-weight-range 1.6666666666666667,15 "
      "--runs 16 --horizon 50 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"gain_range\": [1.548583770354"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", 1.732050807568"), std::string::npos) << r.out;
  const CliRun text = run_cli(
      "simulate --scheme uncertain --encoder linear --control-weight-range 1.6666666666666667,15 "
      "--runs 16 --horizon 5");
  EXPECT_NE(text.out.find("L'_t: the LQR gains of r' in [1.66667, 15]"), std::string::npos)
      << text.out;
  expect_usage_error("simulate --scheme uncertain --l-range 1,2 --control-weight-range 1,3",
                     "--l-range and --control-weight-range exclude each other");
  expect_usage_error("simulate --scheme modulo --control-weight-range 1,3",
                     "--control-weight-range is not read by --scheme modulo");
  expect_usage_error("simulate --scheme uncertain --control-weight-range 3,1",
                     "--control-weight-range = '3,1'");
}

TEST(CliSimulate, TheAuthorsShortcutsAreFlagsCheckedInTheRequestLayer) {
  const CliRun help = run_cli("simulate --help");
  for (const char* flag : {"--first-state", "--si-noise", "--linear-mse-factor", "--modulo-mse",
                           "--power-factor", "--reference-at-sensor", "--decoder-si",
                           "--tracking-cost", "--eta-start", "--draw", "--px-recursion"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  const CliRun r = run_cli(
      "simulate --scheme uncertain --encoder linear --si-noise state-power --draw shared "
      "--power-factor 0.925 --runs 16 --horizon 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("the authors' shortcuts: si_noise state-power, power_factor 0.925, draw "
                       "shared"),
            std::string::npos)
      << r.out;
  expect_usage_error("simulate --scheme linear --si-noise state-power",
                     "--si-noise is not read by --scheme linear");
  expect_usage_error("simulate --scheme uncertain --encoder linear --modulo-mse constant",
                     "--modulo-mse is not read by --scheme uncertain with --encoder linear");
  expect_usage_error("simulate --scheme uncertain --power-factor 0", "--power-factor = 0");
  for (const char* bad : {"nan", "inf", "''", "101"})
    expect_usage_error(std::string("simulate --scheme uncertain --linear-mse-factor ") + bad,
                       "--linear-mse-factor");
  expect_usage_error("simulate --scheme uncertain --draw sometimes", "--draw = 'sometimes'");
  expect_usage_error("simulate --scheme linear --decoder-si synthetic",
                     "--decoder-si synthetic is the modulo decoder's");
}

TEST(CliSimulate, ReproduceFig4JsonGivesEveryCurve) {
  const std::string folder = ::testing::TempDir() + "/modjscc_reproduce_json";
  const CliRun r =
      run_cli("reproduce fig4 --as both --runs 16 --horizon 9 --json --quiet --out " + folder);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"figure\": \"fig4\", \"curves\": [", 0), 0u) << r.out.substr(0, 200);
  for (const char* key :
       {"\"label\": ", "\"as\": \"published\"", "\"as\": \"stated\"", "\"encoder\": \"two-sided\"",
        "\"encoder\": \"modulo\"", "\"scaling\": \"worst\"", "\"scaling\": null",
        "\"gain_range\": [", "\"channel_power\": ", "\"cost_db\": [", "\"cost_stderr_db\": ["})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  // Every curve reports the horizon it ran, in the JSON and in the CSV's curve lines.
  EXPECT_EQ(r.out.find("\"horizon\": 256"), std::string::npos);
  std::ifstream csv(folder + "/fig4_published.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("horizon 9, seed 1"), std::string::npos) << text.substr(0, 600);
  EXPECT_EQ(text.find("horizon 100"), std::string::npos);
  expect_usage_error("reproduce fig3 --as published", "--as");
}

TEST(CliSimulate, CsvHasProvenanceHeaderAndOneRowPerStep) {
  const CliRun r = run_cli("simulate --scheme linear --runs 64 --horizon 20 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t,cost_mean,cost_stderr,predicted_cost\n# modjscc ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("modjscc simulate --scheme linear --runs 64"), std::string::npos)
      << "the provenance line carries the command";
  EXPECT_NE(r.out.find("\n1,"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.out), 2 + 1 + 20);
  const auto last = row_starting(r.out, "20,");
  ASSERT_EQ(last.size(), 4u);
  EXPECT_FALSE(last[3].empty()) << "Scheme 2 has an exact prediction";
}

TEST(CliSimulate, JsonHasTheDocumentedKeysAndMatchesThePrediction) {
  const CliRun r = run_cli("simulate --scheme two-sided --runs 4096 --horizon 100 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_keys(r.out),
            "scheme,runs,horizon,cost_mean,cost_stderr,predicted_cost,prediction,channel_power,"
            "channel_power_stderr,seed,");
  const double mean = json_number(r.out, "cost_mean"), stderr_ = json_number(r.out, "cost_stderr");
  EXPECT_LT(std::abs(mean - json_number(r.out, "predicted_cost")), 4 * stderr_) << r.out;
  const CliRun tracking = run_cli("simulate --scheme tracking --runs 64 --horizon 20 --json");
  ASSERT_EQ(tracking.status, 0) << tracking.err;
  EXPECT_NE(tracking.out.find("\"predicted_cost\": null"), std::string::npos) << tracking.out;
  EXPECT_NE(tracking.out.find("\"alpha\": "), std::string::npos) << "optimized coefficients shown";
}

TEST(CliSimulate, SameBytesForAnyThreadCount) {
  const std::string args =
      "simulate --scheme modulo --alpha 0.75 --beta -1.18 --delta 3.2 --representative centroid "
      "--normalize --runs 300 --horizon 30 --seed 7 --quiet";
  const CliRun one = run_cli(args, "OMP_NUM_THREADS=1");
  const CliRun two = run_cli(args, "OMP_NUM_THREADS=2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const CliRun other = run_cli(
      "simulate --scheme modulo --alpha 0.75 --beta -1.18 --delta 3.2 --representative centroid "
      "--normalize --runs 300 --horizon 30 --seed 8 --quiet");
  EXPECT_NE(one.out, other.out) << "the seed drives every stream";
}

TEST(CliSimulate, WritesTheFileAtomically) {
  const std::string path = testing::TempDir() + "modjscc_simulate.csv";
  ASSERT_EQ(run_cli("simulate --scheme uncertain --encoder linear --scaling random --runs 16 "
                    "--horizon 5 --quiet --out " +
                    path)
                .status,
            0);
  const std::string text = read_file(path);
  EXPECT_EQ(lines(text), 2 + 1 + 5);
  EXPECT_NE(text.find("randomized scaling"), std::string::npos) << text;
}

// Everything after the provenance line (which names the output file).
std::string after_first_line(const std::string& text) {
  return text.substr(text.find('\n') + 1);
}

TEST(CliSimulate, KilledRunResumesToTheSameBytes) {
  const std::string dir = testing::TempDir();
  const std::string full = dir + "modjscc_sim_full.csv", resumed = dir + "modjscc_sim_resumed.csv";
  std::remove(resumed.c_str());
  std::remove((resumed + ".partial").c_str());
  const std::string args =
      "simulate --scheme modulo --alpha 0 --beta 1.19 --delta 3.1 --runs 40960 --horizon 50 "
      "--quiet --out ";
  ASSERT_EQ(run_cli(args + full).status, 0);
  // SIGKILL once the first checkpoint (4096 runs) is on disk.
  ASSERT_NE(run_cli_until_killed(args + resumed, "-s " + resumed + ".partial"), -1);
  ASSERT_FALSE(read_file(resumed + ".partial").empty());
  EXPECT_TRUE(read_file(resumed).empty()) << "no output before the job is complete";
  ASSERT_EQ(run_cli(args + resumed).status, 0);
  EXPECT_EQ(after_first_line(read_file(resumed)), after_first_line(read_file(full)));
  EXPECT_TRUE(read_file(resumed + ".partial").empty()) << "the journal is removed at the end";
  // A journal of another job (here: another seed) is refused and left alone.
  std::ofstream(resumed + ".partial") << "modjscc simulate journal | another job\n";
  const CliRun other = run_cli(args + resumed + " --seed 2");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("journal of another job"), std::string::npos) << other.err;
  EXPECT_FALSE(read_file(resumed + ".partial").empty());
  std::remove((resumed + ".partial").c_str());
}

// A number as text, exactly.
std::string exact(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// The stderr of Jbar_T of `simulate ARGS --json`.
double stderr_at_T(const std::string& args) {
  const CliRun r = run_cli(args + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return json_number(r.out, "cost_stderr");
}

TEST(CliSimulate, TargetStderrStopsAtACheckWithTheNumbersOfThatManyRuns) {
  const std::string job = "simulate --scheme linear --horizon 20 --seed 3";
  const double at_256 = stderr_at_T(job + " --runs 256");
  ASSERT_GT(at_256, 0);
  // Loose: met at the first check (256 runs), far below the cap; exactly the 256-run numbers.
  const CliRun loose =
      run_cli(job + " --runs 8192 --target-stderr " + exact(2 * at_256) + " --json");
  ASSERT_EQ(loose.status, 0) << loose.err;
  EXPECT_EQ(json_number(loose.out, "runs"), 256);
  EXPECT_EQ(json_number(loose.out, "max_runs"), 8192);
  EXPECT_NE(loose.out.find("\"target_met\": true"), std::string::npos) << loose.out;
  EXPECT_LE(json_number(loose.out, "cost_stderr"), 2 * at_256);
  const CliRun plain = run_cli(job + " --runs 256 --json");
  EXPECT_EQ(json_number(loose.out, "cost_mean"), json_number(plain.out, "cost_mean"));
  EXPECT_EQ(json_number(loose.out, "cost_stderr"), json_number(plain.out, "cost_stderr"));
  // Tight: the cap, and the output says the target was not met.
  const CliRun tight =
      run_cli(job + " --runs 1000 --target-stderr " + exact(at_256 / 1000) + " --json");
  ASSERT_EQ(tight.status, 0) << tight.err;
  EXPECT_EQ(json_number(tight.out, "runs"), 1000);
  EXPECT_NE(tight.out.find("\"target_met\": false"), std::string::npos) << tight.out;
  const CliRun csv =
      run_cli(job + " --runs 1000 --target-stderr " + exact(at_256 / 1000) + " --quiet");
  EXPECT_NE(csv.out.find("not met after 1000 of at most 1000 runs"), std::string::npos) << csv.out;
  // Stopping between checks of a block: the same runs and bytes for any thread count.
  const std::string between = job + " --runs 8192 --quiet --target-stderr " + exact(0.6 * at_256);
  const CliRun one = run_cli(between, "OMP_NUM_THREADS=1");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find(" met after "), std::string::npos) << one.out;
  EXPECT_EQ(one.out, run_cli(between, "OMP_NUM_THREADS=2").out);
}

TEST(CliSimulate, TargetStderrResumesFromItsJournalToTheSameBytes) {
  const std::string dir = testing::TempDir();
  const std::string full = dir + "modjscc_target_full.csv";
  const std::string resumed = dir + "modjscc_target_resumed.csv";
  std::remove(resumed.c_str());
  std::remove((resumed + ".partial").c_str());
  const std::string job = "simulate --scheme linear --horizon 50 --quiet";
  // A target met somewhere around 20000 of the 40960 runs.
  const std::string args = job + " --runs 40960 --target-stderr " +
                           exact(stderr_at_T(job + " --runs 20480")) + " --out ";
  ASSERT_EQ(run_cli(args + full).status, 0);
  ASSERT_NE(run_cli_until_killed(args + resumed, "-s " + resumed + ".partial"), -1);
  ASSERT_FALSE(read_file(resumed + ".partial").empty());
  ASSERT_EQ(run_cli(args + resumed).status, 0);
  EXPECT_EQ(after_first_line(read_file(resumed)), after_first_line(read_file(full)));
  EXPECT_NE(read_file(full).find(" met after "), std::string::npos);
  EXPECT_TRUE(read_file(resumed + ".partial").empty());
}

TEST(CliSimulate, BadTargetStderrNamesTheFlag) {
  for (const std::string bad : {"0", "-1", "nan", "inf"})
    expect_usage_error("simulate --scheme linear --target-stderr " + bad, "--target-stderr = ");
  expect_usage_error("simulate --scheme linear --target-stderr x", "--target-stderr");
  expect_usage_error(
      "simulate --scheme linear --runs 2048 --target-stderr 0.1 --shard 1/2 --out "
      "x.part",
      "--target-stderr decides when the whole job stops");
}

TEST(CliSimulate, BadInputIsOneLineAndExitsTwo) {
  expect_usage_error("simulate --scheme bogus", "--scheme");
  expect_usage_error("simulate --runs 10", "--scheme is required");
  expect_usage_error("simulate --scheme linear --runs 0", "--runs = 0");
  expect_usage_error("simulate --scheme linear --runs 1", "--runs = 1");
  expect_usage_error("simulate --scheme linear --horizon 0", "--horizon = 0");
  expect_usage_error("simulate --scheme uncertain --l-range 3,1", "--l-range = '3,1'");
  expect_usage_error("simulate --scheme tracking --r-range 0,3", "--r-range = '0,3'");
  expect_usage_error("simulate --scheme uncertain --l-range nan,3", "--l-range = 'nan,3'");
  expect_usage_error("simulate --scheme uncertain --l-range 1", "--l-range = '1'");
  expect_usage_error("simulate --scheme linear --lambda nan", "--lambda = nan");
  expect_usage_error("simulate --scheme linear --snr-db nan", "--snr-db = nan");
  expect_usage_error("simulate --scheme tracking --reference inf", "--reference = inf");
  expect_usage_error("simulate --scheme modulo --alpha 1", "go together");
  expect_usage_error("simulate --scheme linear --alpha 1 --beta 1 --delta 3", "does not use");
  expect_usage_error("simulate --scheme modulo --alpha 2 --beta 2 --delta 3", "not admissible");
  expect_usage_error("simulate --scheme linear --encoder two-sided",
                     "--encoder two-sided is the tracking benchmark");
}

TEST(CliReproduce, Fig3ShowsModuloBetweenTheBenchmarkAndLinearAtThePublishedLevels) {
  const std::string folder = testing::TempDir() + "modjscc_fig3";
  const CliRun r = run_cli("reproduce fig3 --quiet --out " + folder);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read_file(folder + "/fig3.csv");
  EXPECT_NE(csv.find("\n# modjscc "), std::string::npos) << "the provenance after the columns";
  EXPECT_NE(csv.find("# note: the published modulo curve's Kalman recursion"), std::string::npos);
  EXPECT_FALSE(read_file(folder + "/fig3.png").empty());
  EXPECT_FALSE(read_file(folder + "/fig3_sensor_noise.csv").empty());
  // t = T row: two_sided_mean, _stderr, _predicted, linear (3), published (3), caption (3), ...
  const auto last = row_starting(csv, "200,");
  ASSERT_GE(last.size(), 10u) << csv;
  const double two_sided = std::stod(last[1]), two_sided_se = std::stod(last[2]);
  const double linear = std::stod(last[4]), linear_se = std::stod(last[5]);
  const double published = std::stod(last[7]), caption = std::stod(last[10]);
  // The paper's Fig. 3 levels (docs/control.md, SI model b): 9.9666 and 14.446, within Monte Carlo
  // error plus the finite-horizon transient (under 0.02 at T = 200).
  EXPECT_LT(std::abs(two_sided - 9.9666), 3 * two_sided_se + 0.02) << csv;
  EXPECT_LT(std::abs(linear - 14.446), 3 * linear_se + 0.02) << csv;
  for (double modulo : {published, caption}) {
    EXPECT_LT(two_sided, modulo);
    EXPECT_LT(modulo, linear);
  }
}

TEST(CliReproduce, Fig5FilesAreTheSameBytesForAnyThreadCount) {
  const std::string folder = testing::TempDir() + "modjscc_fig5_threads";
  const std::string args = "reproduce fig5 --quiet --runs 40 --horizon 12 --out " + folder;
  std::vector<std::string> first;
  for (const char* threads : {"OMP_NUM_THREADS=1", "OMP_NUM_THREADS=2"}) {
    ASSERT_EQ(run_cli(args, threads).status, 0);
    std::vector<std::string> files;
    for (const std::string panel : {"_published", "_stated_authors_range"})
      for (const std::string ext : {".csv", ".png"})
        files.push_back(read_file(folder + "/fig5" + panel + ext));
    if (first.empty()) {
      first = files;
      continue;
    }
    for (std::size_t k = 0; k < files.size(); ++k) {
      EXPECT_FALSE(files[k].empty()) << k;
      EXPECT_EQ(files[k], first[k]) << k;
    }
  }
}

TEST(CliReproduce, Fig4AndFig5WriteEveryPanelAndTheirVerdicts) {
  const std::string folder = testing::TempDir() + "modjscc_fig45";
  for (const std::string figure : {"fig4", "fig5"}) {
    const CliRun r =
        run_cli("reproduce " + figure + " --quiet --runs 64 --horizon 40 --out " + folder);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: as published"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("verdict: as stated: modulo - linear"), std::string::npos) << r.out;
    for (const std::string panel :
         {"_published", "_stated_authors_range", "_stated_authors_range_sensor_noise",
          "_stated_caption_range", "_stated_caption_range_sensor_noise"}) {
      const std::string csv = read_file(folder + "/" + figure + panel + ".csv");
      EXPECT_EQ(csv.rfind("t,two_sided_mean,two_sided_stderr,", 0), 0u) << csv;
      EXPECT_NE(csv.find("# verdict: "), std::string::npos) << panel;
      EXPECT_EQ(row_starting(csv, "40,").size(), row_starting(csv, "1,").size());
      EXPECT_FALSE(read_file(folder + "/" + figure + panel + ".png").empty());
    }
  }
}

}  // namespace
