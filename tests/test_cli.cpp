// The modjscc command line: output shapes, determinism, and bad input (one line, exit 2).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace {

using modjscc::test::CliRun;
using modjscc::test::expect_usage_error;
using modjscc::test::lines;
using modjscc::test::run_cli;

const std::string encoder = " --alpha 0 --beta 1.6 --delta 2.2";

TEST(Cli, JsonHasExactlyTheDocumentedKeysInOrder) {
  const CliRun r = run_cli("sdr --snr-db 10 --px 1 --pz 0.111111" + encoder + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::string keys;
  for (std::size_t at = r.out.find('"'); at != std::string::npos;) {
    const std::size_t end = r.out.find('"', at + 1);
    const std::string token = r.out.substr(at + 1, end - at - 1);
    if (r.out[end + 1] == ':') keys += token + ",";
    at = r.out.find('"', end + 1);
  }
  EXPECT_EQ(keys,
            "snr_db,px,pz,representative,alpha,beta,delta,power,admissible,sdr,sdr_db,"
            "distortion,error_estimate,sdr_linear,sdr_two_sided,sdr_no_si,");
  EXPECT_NE(r.out.find("\"representative\": \"lattice\""), std::string::npos);
  EXPECT_NE(r.out.find("\"admissible\": false"), std::string::npos);  // power 1.011
}

TEST(Cli, SameBytesForAnyThreadCount) {
  const std::string args = "sdr --snr-db 30 --pz 0.111111" + encoder + " --json";
  const CliRun one = run_cli(args, "OMP_NUM_THREADS=1"), two = run_cli(args, "OMP_NUM_THREADS=2");
  ASSERT_EQ(one.status, 0);
  EXPECT_EQ(one.out, two.out);
}

TEST(Cli, NormalizeGivesUnitPower) {
  const CliRun r = run_cli(
      "sdr --snr-db 10 --si-correlation 0.9 --alpha 0.75 --beta -1.18 --delta 3.2 "
      "--representative centroid --normalize --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t at = r.out.find("\"power\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(r.out.substr(at + 9)), 1.0, 1e-12);
  EXPECT_NE(r.out.find("\"admissible\": true"), std::string::npos);
}

TEST(Cli, BatchWritesOneRowPerPointAndNamesBadLines) {
  const std::string good = testing::TempDir() + "modjscc_points.csv";
  std::ofstream(good) << "snr_db,px,pz,alpha,beta,delta,representative\n"
                         "10,1,0.111111,0,1.6,2.2,lattice\n7,1,0.2346,0.75,-1.18,3.2,centroid\n";
  const CliRun r = run_cli("sdr --input " + good);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out), 3);
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "snr_db,px,pz,representative,alpha,beta,delta,power,admissible,sdr,sdr_db,"
            "distortion,error_estimate,sdr_linear,sdr_two_sided,sdr_no_si");
  const std::string bad = testing::TempDir() + "modjscc_bad.csv";
  std::ofstream(bad) << "snr_db,px,pz,alpha,beta,delta\n10,1,0.1,0,1.6,2.2\n10,1,-1,0,1,1\n";
  const CliRun b = run_cli("sdr --input " + bad);
  EXPECT_EQ(b.status, 2);
  EXPECT_EQ(lines(b.err), 1);
  EXPECT_NE(b.err.find(":3: pz = -1"), std::string::npos) << b.err;
  EXPECT_TRUE(b.out.empty());
}

TEST(Cli, BadInputIsOneLineNamingTheFlagAndExitsTwo) {
  const std::string base = "sdr --snr-db 10 --pz 0.1 --alpha 0 --beta 1.6";
  const std::pair<std::string, std::string> cases[] = {
      {base + " --delta 0", "--delta = 0 is outside the valid range (0, inf)"},
      {base + " --delta -2", "--delta = -2"},
      {base + " --delta inf", "--delta = inf"},
      {base + " --delta nan", "--delta = nan"},
      {base + " --delta 2 --px 0", "--px = 0"},
      {base + " --delta 2 --px -1", "--px = -1"},
      {"sdr --snr-db 10 --pz -0.1 --alpha 0 --beta 1.6 --delta 2", "--pz = -0.1"},
      {"sdr --snr-db nan --pz 0.1 --alpha 0 --beta 1.6 --delta 2", "--snr-db = nan"},
      {"sdr --snr-db 10 --si-correlation 1 --alpha 0 --beta 1.6 --delta 2", "--si-correlation = 1"},
      {base + " --delta abc", "--delta"},
      {base, "--delta is required"},
      {"sdr --pz 0.1" + encoder, "--snr-db or --snr"},
      {base + " --delta 2 --representative middle", "--representative"},
      {"sdr --snr-db 10 --pz 1 --alpha 0 --beta 1.6 --delta 0.001", "outside supported range"},
  };
  for (const auto& [arguments, expected] : cases) expect_usage_error(arguments, expected);
}

TEST(Cli, ExampleRunsAndVersionPrints) {
  const CliRun example = run_cli("example");
  EXPECT_EQ(example.status, 0);
  EXPECT_NE(example.out.find("two-sided bound"), std::string::npos);
  const CliRun version = run_cli("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("modjscc ", 0), 0u);
}

}  // namespace
