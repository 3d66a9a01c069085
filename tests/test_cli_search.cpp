// `modjscc optimize` and `modjscc table`, run as a user would: output shapes, grid validation,
// determinism across thread counts, and resuming a killed table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>

#include "checksum.hpp"  // the tool's, to forge a part that is well formed but wrong
#include "cli_runner.hpp"

namespace {

using modjscc::test::CliRun;
using modjscc::test::expect_usage_error;
using modjscc::test::has_lines;
using modjscc::test::json_keys;
using modjscc::test::lines;
using modjscc::test::read_file;
using modjscc::test::run_cli;
using modjscc::test::run_cli_until_killed;

TEST(CliOptimize, JsonHasExactlyTheDocumentedKeys) {
  const CliRun r = run_cli("optimize --snr-db 10 --px 1 --pz 0.111111 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out), 1);
  EXPECT_EQ(json_keys(r.out),
            "snr_db,px,pz,representative,alpha,beta,delta,power,sdr,sdr_db,linear,sdr_linear,"
            "sdr_two_sided,evaluations,status,");
  EXPECT_NE(r.out.find("\"status\": \"converged\""), std::string::npos) << r.out;
  const CliRun summary =
      run_cli("optimize --snr-db 10 --si-correlation 0.9 --representative centroid");
  ASSERT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("centroid representative"), std::string::npos) << summary.out;
}

TEST(CliOptimize, TheSlopedFamilyReportsItsCellsAndGain) {
  const CliRun r = run_cli("optimize --snr-db 10 --pz 0.111111 --family sloped --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(json["family"], "sloped");
  EXPECT_GE(json["sdr_sloped"].get<double>(), json["sdr"].get<double>() * (1 - 1e-9));
  EXPECT_GE(json["gain_db"].get<double>(), -1e-9);
  EXPECT_LE(json["sloped_power"].get<double>(), 1.0);
  EXPECT_EQ(json["cell_slopes"].size(), 4u);
  const CliRun modulo = run_cli("optimize --snr-db 10 --pz 0.111111 --family modulo --json");
  ASSERT_EQ(modulo.status, 0) << modulo.err;
  EXPECT_EQ(modulo.out.find("family"), std::string::npos) << modulo.out;
  expect_usage_error("optimize --snr-db 10 --pz 0.111111 --family curved", "--family");
  expect_usage_error("optimize --snr-db 10 --pz 1e-4 --family sloped", "--pz = 0.0001");
}

TEST(CliOptimize, BadInputIsOneLineAndExitsTwo) {
  const std::pair<std::string, std::string> cases[] = {
      {"optimize --snr-db 10 --pz 0", "--pz = 0"},
      {"optimize --snr-db nan --pz 0.1", "--snr-db = nan"},
      {"optimize --snr-db 10", "--pz or --si-correlation"},
      {"optimize --pz 0.1", "--snr-db or --snr"},
      {"optimize --snr-db 10 --pz 0.1 --representative middle", "--representative"},
  };
  for (const auto& [arguments, expected] : cases) expect_usage_error(arguments, expected);
}

TEST(CliTable, MalformedGridsAreRefusedBeforeAnyWork) {
  const std::string out = testing::TempDir() + "modjscc_refused.csv";
  std::remove(out.c_str());
  const std::pair<std::string, std::string> cases[] = {
      {"--snr-db 1:0:1", "STOP is below START"},
      {"--snr-db 0:10:0", "STEP must be > 0"},
      {"--snr-db 0:10:-1", "STEP must be > 0"},
      {"--snr-db nan:10:1", "not finite"},
      {"--snr-db 0:10", "three fields"},
      {"--px-over-pz-db 1,x", "'x' is not a number"},
      {"--px-over-pz-db 1,,2", "'' is not a number"},
      {"--px-over-pz-db 1e6", "--px-over-pz-db"},
  };
  for (const auto& [arguments, expected] : cases) {
    expect_usage_error("table " + arguments + " --out " + out, expected);
    EXPECT_TRUE(read_file(out).empty() && read_file(out + ".partial").empty()) << arguments;
  }
}

TEST(CliTable, RowsInGridOrderSameBytesForAnyThreadCount) {
  const std::string one = testing::TempDir() + "modjscc_table_1.csv",
                    two = testing::TempDir() + "modjscc_table_2.csv";
  const std::string args = "table --snr-db 0,10 --px-over-pz-db 0:10:10 --quiet --out ";
  ASSERT_EQ(run_cli(args + one, "SOURCE_DATE_EPOCH=0 OMP_NUM_THREADS=1").status, 0);
  ASSERT_EQ(run_cli(args + two, "SOURCE_DATE_EPOCH=0 OMP_NUM_THREADS=2").status, 0);
  const std::string text = read_file(one);
  EXPECT_EQ(text, read_file(two));
  EXPECT_EQ(lines(text), 6);  // header, provenance, 4 rows
  EXPECT_EQ(text.rfind("snr_db,px_over_pz_db,si_correlation_squared,representative,alpha,beta,"
                       "delta,power,sdr,sdr_db,sdr_linear,sdr_two_sided,status\n# modjscc ",
                       0),
            0u);
  EXPECT_NE(text.find(" | started 1970-01-01T00:00:00Z\n0,0,0.5,lattice,"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\n10,10,"), std::string::npos);
  EXPECT_TRUE(read_file(one + ".partial").empty()) << "the journal is removed at the end";
  const std::string jsonl = testing::TempDir() + "modjscc_table.jsonl";
  ASSERT_EQ(run_cli("table --snr-db 0 --px-over-pz-db 0 --format jsonl --out " + jsonl).status, 0);
  EXPECT_EQ(json_keys(read_file(jsonl)),
            "snr_db,px_over_pz_db,si_correlation_squared,representative,alpha,beta,delta,power,"
            "sdr,sdr_db,sdr_linear,sdr_two_sided,status,");
}

TEST(CliTable, ALogGetsStatusLinesAtTheProgressInterval) {
  // stderr is a file here, as in a Slurm log: no bar, a status line at most every interval.
  const std::string out = testing::TempDir() + "modjscc_table_progress.csv";
  const std::string args = "table --snr-db 0:20:10 --px-over-pz-db 0:10:10 --out " + out;
  const CliRun logged = run_cli(args + " --progress-interval 0.000001");
  ASSERT_EQ(logged.status, 0) << logged.err;
  EXPECT_NE(logged.err.find("modjscc table: 1/6 points (16.7%), "), std::string::npos)
      << logged.err;
  EXPECT_NE(logged.err.find(" points/s, ETA "), std::string::npos) << logged.err;
  EXPECT_NE(logged.err.find("modjscc table: 6/6 points (100.0%), "), std::string::npos);
  EXPECT_NE(logged.err.find(", done in "), std::string::npos) << logged.err;
  EXPECT_EQ(logged.err.find('\r'), std::string::npos) << "no bar in a log";
  for (const char* silent : {" --progress-interval 0", " --quiet", ""}) {
    const CliRun r = run_cli(args + silent);  // the default 30 s outlasts this job
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "") << silent;
  }
  for (const char* value : {"-1", "nan", "inf", "''", "86401"}) {
    const CliRun bad = run_cli(args + " --progress-interval " + value);
    EXPECT_EQ(bad.status, 2) << value;
    EXPECT_NE(bad.err.find("--progress-interval"), std::string::npos) << bad.err;
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A part with its first line edited and its checksum made to match again.
std::string forged(const std::string& part, const std::string& from, const std::string& to) {
  std::string body = part.substr(0, part.rfind("checksum "));
  body.replace(body.find(from), from.size(), to);
  return body + "checksum " + modjscc::cli::checksum(body) + "\n";
}

// `merge GIVEN... --out OUT` exits 2 with one line that says `said`.
void expect_merge_refused(const std::vector<std::string>& given, const std::string& out,
                          const std::string& said) {
  std::string args = "merge";
  for (const std::string& part : given) args += " " + part;
  const CliRun r = run_cli(args + " --out " + out);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_NE(r.err.find(said), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliMerge, ShardsMergeToTheUnshardedBytesAndBadPartsAreRefused) {
  const std::string dir = testing::TempDir() + "modjscc_merge_";
  const std::string grid = "table --snr-db 0:25:5 --px-over-pz-db 0:20:5 --quiet --out ";  // 6x5
  const std::string epoch = "SOURCE_DATE_EPOCH=1700000000";
  ASSERT_EQ(run_cli(grid + dir + "whole.csv", epoch).status, 0);
  std::vector<std::string> parts;
  for (int k = 1; k <= 4; ++k) {
    parts.push_back(dir + "p" + std::to_string(k));
    const CliRun r = run_cli(grid + parts.back() + " --shard " + std::to_string(k) + "/4", epoch);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  // In any order, the parts give the unsharded file byte for byte.
  const CliRun merged = run_cli("merge " + parts[2] + " " + parts[0] + " " + parts[3] + " " +
                                parts[1] + " --out " + dir + "merged.csv");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(read_file(dir + "merged.csv"), read_file(dir + "whole.csv"));

  auto refused = [&](const std::vector<std::string>& given, const std::string& said) {
    expect_merge_refused(given, dir + "refused.csv", said);
  };
  refused({parts[0], parts[1], parts[3]}, "share 3/4 of the job is missing");
  refused({parts[0], parts[1], parts[2], parts[3], parts[1]},
          "'" + parts[1] + "' repeats share 2/4");
  const std::string text = read_file(parts[2]);
  write_text(dir + "truncated", text.substr(0, text.size() / 2));
  refused({parts[0], parts[1], dir + "truncated", parts[3]}, "truncated or damaged");
  std::string flipped = text;
  flipped[flipped.find('\t', flipped.find("\n", flipped.find("\n") + 1)) + 3] ^= 1;
  write_text(dir + "flipped", flipped);
  refused({parts[0], parts[1], dir + "flipped", parts[3]}, "'" + dir + "flipped' is truncated");
  write_text(dir + "old", forged(text, "modjscc 0.1.0", "modjscc 0.0.9"));
  refused({parts[0], parts[1], dir + "old", parts[3]},
          "'" + dir + "old' comes from another version");
  write_text(dir + "other", forged(text, "--snr-db 0:25:5", "--snr-db 0:25:4"));
  refused({parts[0], parts[1], dir + "other", parts[3]},
          "'" + dir + "other' is a part of another job");
  refused({dir + "whole.csv"}, "is not a part written by table or simulate --shard");
  for (const char* value : {"5/4", "0/4", "1/0", "nan/4", "1/inf", "''", "3"}) {
    const CliRun bad = run_cli(grid + dir + "x --shard " + value);
    EXPECT_EQ(bad.status, 2) << value;
    EXPECT_NE(bad.err.find("--shard"), std::string::npos) << bad.err;
  }
}

TEST(CliMerge, SimulationSharesMergeToTheUnshardedBytesAndBadPartsAreRefused) {
  const std::string dir = testing::TempDir() + "modjscc_merge_sim_";
  const std::string job = "simulate --scheme modulo --runs 4096 --horizon 8 --seed 3 --quiet";
  const std::string epoch = "SOURCE_DATE_EPOCH=1700000000";
  for (const std::string format : {"", " --json"}) {
    const std::string whole = dir + "whole" + (format.empty() ? ".csv" : ".json");
    ASSERT_EQ(run_cli(job + format + " --out " + whole, epoch).status, 0);
    std::vector<std::string> parts;
    for (int k = 1; k <= 4; ++k) {
      parts.push_back(dir + "p" + std::to_string(k) + (format.empty() ? "" : "j"));
      // Each share with another thread count: the runs' order is fixed, not the threads'.
      const CliRun r =
          run_cli(job + format + " --out " + parts.back() + " --shard " + std::to_string(k) + "/4",
                  epoch + " OMP_NUM_THREADS=" + std::to_string(k));
      ASSERT_EQ(r.status, 0) << r.err;
    }
    const CliRun merged = run_cli("merge " + parts[3] + " " + parts[1] + " " + parts[0] + " " +
                                      parts[2] + " --out " + dir + "merged",
                                  epoch);
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_EQ(read_file(dir + "merged"), read_file(whole)) << format;
  }

  auto refused = [&](const std::vector<std::string>& given, const std::string& said) {
    expect_merge_refused(given, dir + "refused.csv", said);
  };
  const std::vector<std::string> p = {dir + "p1", dir + "p2", dir + "p3", dir + "p4"};
  refused({p[0], p[1], p[3]}, "share 3/4 of the job is missing");
  refused({p[0], p[1], p[2], p[3], p[2]}, "'" + p[2] + "' repeats share 3/4");
  const std::string text = read_file(p[1]);
  write_text(dir + "truncated", text.substr(0, text.size() * 2 / 3));
  refused({p[0], dir + "truncated", p[2], p[3]}, "'" + dir + "truncated' is truncated or damaged");
  std::string flipped = text;  // one hexadecimal digit of an accumulated sum
  flipped[flipped.find("0x1.", flipped.find("block ")) + 5] ^= 1;
  write_text(dir + "flipped", flipped);
  refused({p[0], dir + "flipped", p[2], p[3]}, "'" + dir + "flipped' is truncated or damaged");
  write_text(dir + "old", forged(text, "modjscc 0.1.0", "modjscc 0.0.9"));
  refused({p[0], dir + "old", p[2], p[3]}, "'" + dir + "old' comes from another version");
  write_text(dir + "seed", forged(text, "seed 3", "seed 4"));
  refused({p[0], dir + "seed", p[2], p[3]}, "'" + dir + "seed' is a part of another job");
  // Arguments that would say where the merge writes are not a job's.
  write_text(dir + "aimed", forged(text, "\"--runs\"", "\"--out\",\"" + dir + "x\",\"--runs\""));
  refused({p[0], dir + "aimed", p[2], p[3]}, "'" + dir + "aimed' has arguments that are not");
  // A table's part among a simulation's.
  ASSERT_EQ(
      run_cli("table --snr-db 0 --px-over-pz-db 0 --quiet --shard 1/1 --out " + dir + "table_part")
          .status,
      0);
  refused({p[0], dir + "table_part", p[2], p[3]}, "is a part of another job");
  // --shard needs --out, and at most one share per block of 1024 runs.
  const CliRun no_out = run_cli(job + " --shard 1/4");
  EXPECT_EQ(no_out.status, 2);
  EXPECT_NE(no_out.err.find("--out is required with --shard"), std::string::npos) << no_out.err;
  for (const char* value : {"5/4", "0/4", "1/0", "nan/4", "1/inf", "''", "3"}) {
    const CliRun bad = run_cli(job + " --out " + dir + "x --shard " + value);
    EXPECT_EQ(bad.status, 2) << value;
    EXPECT_NE(bad.err.find("--shard"), std::string::npos) << bad.err;
  }
  const CliRun too_many = run_cli(job + " --shard 1/5 --out " + dir + "x");
  EXPECT_EQ(too_many.status, 2);
  EXPECT_NE(too_many.err.find("--shard"), std::string::npos) << too_many.err;
  EXPECT_NE(too_many.err.find("N <= 4"), std::string::npos) << too_many.err;
}

TEST(CliTable, KilledRunResumesToTheSameBytes) {
  const std::string dir = testing::TempDir();
  const std::string full = dir + "modjscc_uninterrupted.csv", resumed = dir + "modjscc_resumed.csv";
  std::remove(resumed.c_str());
  std::remove((resumed + ".partial").c_str());
  const std::string args = "table --snr-db 0:20:5 --px-over-pz-db 0:20:10 --quiet --out ";
  const std::string env = "SOURCE_DATE_EPOCH=1765600000 OMP_NUM_THREADS=1";
  ASSERT_EQ(run_cli(args + full, env).status, 0);
  // SIGKILL once the journal holds two rows (two header lines come first).
  ASSERT_NE(run_cli_until_killed(args + resumed, has_lines(resumed + ".partial", 4), env), -1);
  const std::string journal = read_file(resumed + ".partial");
  ASSERT_GE(lines(journal), 4);
  EXPECT_TRUE(read_file(resumed).empty()) << "no output before the table is complete";
  // A row torn mid-write, as a kill during the append would leave it.
  std::ofstream(resumed + ".partial", std::ios::app) << "7\t10,10,0.9,lattice,0.01";
  ASSERT_EQ(run_cli(args + resumed, env).status, 0);
  EXPECT_EQ(read_file(resumed), read_file(full));
  EXPECT_TRUE(read_file(resumed + ".partial").empty());
}

TEST(CliTable, JournalOfAnotherJobIsNotOverwritten) {
  const std::string out = testing::TempDir() + "modjscc_other.csv";
  std::ofstream(out + ".partial") << "modjscc table journal | something else\n# header\n";
  const CliRun r = run_cli("table --snr-db 0 --px-over-pz-db 0 --quiet --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("different job"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(out + ".partial"), "modjscc table journal | something else\n# header\n");
  std::remove((out + ".partial").c_str());
}

TEST(CliBounds, DefaultIsTheFig3SetupAndJsonHasTheDocumentedKeys) {
  const CliRun summary = run_cli("");  // `modjscc` alone: bounds on the paper's Fig. 3 setup
  ASSERT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("lambda = 2, sigma_W^2 = 1, SNR = 6 dB, q = 5, r = 1"),
            std::string::npos)
      << summary.out;
  EXPECT_NE(summary.out.find("Theorem 2"), std::string::npos);
  const CliRun r = run_cli("bounds --sigma-z2 0.125 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_keys(r.out),
            "S,L,two_sided,P,rho,sdr,cost,linear,P,rho,sdr,cost,modulo,P,rho,sdr,cost,alpha,beta,"
            "delta,power,impossibility,achievable,");
  EXPECT_NE(r.out.find("\"impossibility\": 9.27480924084"), std::string::npos) << r.out;
}

TEST(CliBounds, BadInputIsOneLineAndExitsTwo) {
  const std::pair<std::string, std::string> cases[] = {
      {"bounds --q -1", "--q = -1"},
      {"bounds --r 0", "--r = 0"},
      {"bounds --sigma-w2 0", "--sigma-w2 = 0"},
      {"bounds --sigma-z2 -1", "--sigma-z2 = -1"},
      {"bounds --lambda nan", "--lambda = nan"},
      {"bounds --si-correlation 1.5", "--si-correlation = 1.5"},
      {"bounds --alpha 1 --beta 1", "go together"},
      {"bounds --alpha 0.8 --beta -1.15 --delta 3.15", "E[A^2] = 2.41"},
      {"bounds --lambda 5 --snr-db -3 --si-correlation 0.5", "no finite steady-state cost"},
  };
  for (const auto& [arguments, expected] : cases) expect_usage_error(arguments, expected);
}

TEST(CliHorizon, WritesTheCostCurvesAndRefusesABadHorizon) {
  const CliRun r = run_cli("horizon --horizon 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("T,two_sided_cost,linear_cost,modulo_cost\n# modjscc ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(" fixed modulo coefficients\n1,"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.out), 7);
  expect_usage_error("horizon --horizon 0", "--horizon = 0");
  expect_usage_error("horizon", "--horizon is required");
  expect_usage_error("horizon --horizon 5 --schedule weekly", "--schedule");
  expect_usage_error("horizon --horizon 5 --q -2", "--q = -2");
}

TEST(CliPlot, DrawsThePictureAndWritesItsData) {
  const std::string picture = testing::TempDir() + "modjscc_sdr.svg";
  const CliRun r = run_cli("plot sdr --si-correlation 0.9 --snr-db 0,10 --quiet --out " + picture);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(picture).find("<svg"), std::string::npos);
  const std::string data = read_file(testing::TempDir() + "modjscc_sdr.csv");
  EXPECT_NE(data.find("snr_db,no_si_db,linear_db,optimized_lattice_db,optimized_centroid_db,"
                      "chen_tuncel_db,kochman_zamir_mmse_db,kochman_zamir_linear_db,two_sided_db\n"
                      "# modjscc "),
            std::string::npos)
      << data;
  EXPECT_EQ(lines(data), 4);
  const CliRun bad = run_cli("plot sdr --pz 0.1 --out picture.gif");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--out = 'picture.gif' must end in .png, .svg or .pdf"), std::string::npos)
      << bad.err;
  const CliRun missing = run_cli("plot sdr --out x.png");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("--pz or --si-correlation"), std::string::npos) << missing.err;
}

// ---- Figures: formats, the script beside the data, hostile names ----

namespace fs = std::filesystem;

std::string shell_word(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A fresh, empty folder for one test.
fs::path figure_folder(const std::string& name) {
  const fs::path folder = fs::path(testing::TempDir()) / ("modjscc_figures_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// Whether `bytes` start as a picture in `format` does.
bool is_picture(const std::string& bytes, const std::string& format) {
  if (format == "png") return bytes.rfind("\x89PNG", 0) == 0;
  if (format == "pdf") return bytes.rfind("%PDF", 0) == 0;
  return bytes.rfind("<?xml", 0) == 0 || bytes.rfind("<svg", 0) == 0;
}

// The figure STEM.<format> with its data (STEM + data_suffix) and script (STEM.gp) in
// `folder`: the picture is in its format, and the script, run by gnuplot in that folder, draws
// it again from the data.
void expect_figure(const fs::path& folder, const std::string& stem, const std::string& format,
                   const std::string& data_suffix = ".csv") {
  const fs::path picture = folder / (stem + "." + format);
  ASSERT_TRUE(is_picture(read_file(picture.string()), format)) << picture;
  const std::string data = read_file((folder / (stem + data_suffix)).string());
  EXPECT_NE(data.find('\n'), std::string::npos) << stem << data_suffix;
  const std::string script = read_file((folder / (stem + ".gp")).string());
  ASSERT_NE(script.find("\nplot "), std::string::npos) << script;
  fs::remove(picture);
  const std::string rerun = "cd " + shell_word(folder.string()) + " && gnuplot " +
                            shell_word("./" + stem + ".gp") + " 2>&1";
  EXPECT_EQ(std::system(rerun.c_str()), 0) << rerun;
  EXPECT_TRUE(is_picture(read_file(picture.string()), format)) << "redrawn " << picture;
}

TEST(CliPlot, EveryFigureCommandDrawsPngSvgAndPdfWithARunnableScript) {
  const fs::path folder = figure_folder("formats");
  const std::string in = shell_word(folder.string()) + "/";
  for (const std::string format : {"png", "svg", "pdf"}) {
    const CliRun r = run_cli("plot sdr --si-correlation 0.9 --snr-db 0 --quiet --out " + in +
                             "sdr." + format + " --format " + format);
    ASSERT_EQ(r.status, 0) << r.err;
    expect_figure(folder, "sdr", format);
  }
  ASSERT_EQ(run_cli("horizon --horizon 4 --plot " + in + "horizon.pdf").status, 0);
  expect_figure(folder, "horizon", "pdf");
  EXPECT_NE(read_file((folder / "horizon.gp").string()).find("Theorem 1, Gaussian error"),
            std::string::npos);
  ASSERT_EQ(
      run_cli("ceiling --snr-db 0 --pz 1 --out " + in + "map.csv --plot " + in + "map.pdf").status,
      0);
  expect_figure(folder, "map", "pdf", "_segments.csv");
  EXPECT_EQ(read_file((folder / "map.csv").string()).rfind("lower,upper,offset,slope\n", 0), 0u);
  {
    std::ofstream table(folder / "table.csv");
    table << "snr_db,px_over_pz_db,gap_lattice_db,gap_centroid_db\n0,0,0,0\n10,0,0.1,0.2\n"
             "0,10,0.3,0.2\n10,10,0.05,0.04\n";
  }
  ASSERT_EQ(run_cli("plot gap --table " + in + "table.csv --out " + in + "gap.pdf").status, 0);
  expect_figure(folder, "gap", "pdf", "_curves.csv");
  for (const auto& [figure, stem, format] :
       {std::tuple{"fig3 --format pdf", "fig3", "pdf"},
        std::tuple{"fig4 --as published --format svg", "fig4_published", "svg"},
        std::tuple{"fig5 --as published --format pdf", "fig5_published", "pdf"}}) {
    const CliRun r = run_cli(std::string("reproduce ") + figure +
                             " --runs 4 --horizon 3 --quiet --out " + in + "figs");
    ASSERT_EQ(r.status, 0) << figure << "\n" << r.err;
    expect_figure(folder / "figs", stem, format);
  }
  // Monte Carlo curves over their 95% bands; the terminal cost's step is marked.
  const std::string fig3 = read_file((folder / "figs" / "fig3.gp").string());
  EXPECT_NE(fig3.find("1.96*$"), std::string::npos) << fig3;
  EXPECT_NE(fig3.find("95% bands"), std::string::npos) << fig3;
  EXPECT_NE(fig3.find("terminal cost"), std::string::npos) << fig3;
}

TEST(CliPlot, FormatAndExtensionMustAgree) {
  expect_usage_error("plot sdr --pz 0.1 --out fig.png --format pdf",
                     "--format = 'pdf' disagrees with --out = 'fig.png', a .png file");
  expect_usage_error("plot sdr --pz 0.1 --out fig --format pdf",
                     "--out = 'fig' must end in .png, .svg or .pdf");
  expect_usage_error("plot sdr --pz 0.1 --out fig.png --format jpg",
                     "--format = 'jpg' is not one of: png, svg, pdf");
  expect_usage_error("reproduce fig3 --format eps", "--format = 'eps' is not one of");
  // Where the picture is --plot, its format is --plot-format (horizon's --format names its rows).
  expect_usage_error("ceiling --snr-db 0 --pz 1 --plot-format pdf", "--plot-format needs --plot");
  expect_usage_error("horizon --horizon 3 --plot-format pdf", "--plot-format needs --plot");
  expect_usage_error("horizon --horizon 3 --plot h.svg --plot-format png",
                     "--plot-format = 'png' disagrees with --plot = 'h.svg'");
  expect_usage_error("horizon --horizon 3 --format pdf", "--format = 'pdf' is not one of: csv");
  expect_usage_error("horizon --horizon 3 --plot h.svg --out h.gp",
                     "--out = 'h.gp' is also the figure's script file");
  // Upper-case extensions name their format too; --format may repeat it.
  const fs::path folder = figure_folder("upper");
  ASSERT_EQ(run_cli("horizon --horizon 2 --plot-format pdf --plot " +
                    shell_word((folder / "h.PDF").string()))
                .status,
            0);
  EXPECT_TRUE(is_picture(read_file((folder / "h.PDF").string()), "pdf"));
}

TEST(CliPlot, HostileFileNamesReachTheScriptOnlyEscaped) {
  const fs::path folder = figure_folder("hostile");
  // Quotes, a backslash, spaces, command substitution (backquotes run commands inside gnuplot's
  // double-quoted strings) and a tab; then names gnuplot reads as a command ('<'), a pipe ('|'),
  // a datablock ('$') or a special file.
  for (const std::string stem :
       {"a \"b\" \\c 'd' `touch X` $(touch Y)\tz", "<touch X", "|touch X", "$data", "-", "+"}) {
    const CliRun r =
        run_cli("horizon --horizon 2 --plot " + shell_word((folder / (stem + ".svg")).string()));
    ASSERT_EQ(r.status, 0) << stem << "\n" << r.err;
    expect_figure(folder, stem, "svg");
  }
  EXPECT_FALSE(fs::exists(folder / "X"));
  EXPECT_FALSE(fs::exists(folder / "Y"));
  EXPECT_FALSE(fs::exists("X"));
  // The gap figure refuses to overwrite its own table.
  {
    std::ofstream table(folder / "g_curves.csv");
    table << "snr_db,px_over_pz_db,gap_lattice_db,gap_centroid_db\n0,0,0,0\n";
  }
  expect_usage_error("plot gap --table " + shell_word((folder / "g_curves.csv").string()) +
                         " --out " + shell_word((folder / "g.png").string()),
                     "is also the figure's data file");
}

TEST(CliCeiling, JsonHasTheDocumentedKeysAndTheMapIsWrittenAndDrawn) {
  const std::string csv = testing::TempDir() + "modjscc_ceiling.csv";
  const std::string picture = testing::TempDir() + "modjscc_ceiling.svg";
  const CliRun r = run_cli("ceiling --snr-db 0 --pz 1 --json --out " + csv + " --plot " + picture);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out), 1);
  const auto json = nlohmann::ordered_json::parse(r.out);
  std::string keys;
  for (const auto& item : json.items()) keys += item.key() + ",";
  EXPECT_EQ(keys,
            "snr_db,px,pz,sdr,sdr_db,sdr_error_estimate,power,sdr_modulo,sdr_modulo_db,gap_db,"
            "sdr_two_sided,gap_to_bound_db,pieces,symmetry,min_slope,max_slope,best_start,starts,"
            "modulo_lattice,modulo_centroid,breakpoints,offsets,slopes,");
  EXPECT_GE(json["sdr"].get<double>(), json["sdr_modulo"].get<double>() * (1 - 1e-9));
  EXPECT_LE(json["power"].get<double>(), 1.0);
  EXPECT_NEAR(json["gap_db"].get<double>(),
              10 * std::log10(json["sdr"].get<double>() / json["sdr_modulo"].get<double>()), 1e-12);
  ASSERT_EQ(json["starts"].size(), 4u);
  EXPECT_EQ(json["starts"][0]["name"], "linear");
  EXPECT_TRUE(json["starts"][0].contains("sdr"));
  const std::size_t pieces = json["pieces"].get<std::size_t>();
  EXPECT_EQ(json["slopes"].size(), pieces);
  EXPECT_EQ(json["breakpoints"].size(), pieces - 1);
  // The CSV holds the same pieces, after its header and provenance line.
  const std::string data = read_file(csv);
  EXPECT_EQ(data.rfind("lower,upper,offset,slope\n# modjscc ", 0), 0u) << data;
  EXPECT_NE(data.find("\n-inf,"), std::string::npos) << data;
  EXPECT_EQ(lines(data), static_cast<int>(pieces) + 2);
  EXPECT_NE(read_file(picture).find("<svg"), std::string::npos);
}

TEST(CliPlot, GapDrawsACeilingTableAndRefusesOtherFiles) {
  const std::string table = testing::TempDir() + "modjscc_gap_table.csv";
  {
    std::ofstream out(table);
    out << "# a provenance line\n"
           "snr_db,px_over_pz_db,sdr_lattice,sdr_centroid,sdr_ceiling,gap_lattice_db,"
           "gap_centroid_db,power,pieces,best_start,sdr_two_sided,gap_to_bound_db\n"
           "0,0,3,3,3,0,0,1,3,modulo,4,1.2\n10,0,12,12,12,0.001,0.001,1,3,modulo,22,2.6\n"
           "0,10,13.6,13.6,14.3,0.2,0.2,1,55,linear,22,1.9\n10,10,36.6,36.7,37,0.044,0.041,1,29,"
           "modulo,121,5.1\n";
  }
  const std::string picture = testing::TempDir() + "modjscc_gap.svg";
  const CliRun r = run_cli("plot gap --table " + table + " --out " + picture);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(picture).find("<svg"), std::string::npos);
  const std::string other = testing::TempDir() + "modjscc_not_gap.csv";
  {
    std::ofstream out(other);
    out << "snr_db,sdr\n0,1\n";
  }
  expect_usage_error("plot gap --table " + other + " --out " + picture,
                     "has no column px_over_pz_db");
  expect_usage_error("plot gap --table /nonexistent.csv --out " + picture, "--table");
  // A damaged cell or a truncated row names the file and line, not the column as a flag.
  const std::string damaged = testing::TempDir() + "modjscc_gap_damaged.csv";
  {
    std::ifstream in(table);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(damaged) << text.substr(0, text.rfind("0.044"))
                           << "x,0.041,1,29,modulo,121,5.1\n";
  }
  expect_usage_error("plot gap --table " + damaged + " --out " + picture,
                     "has 'x' in column gap_lattice_db, not a number");
  {
    std::ifstream in(table);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(damaged) << text.substr(0, text.size() - 20);
  }
  expect_usage_error("plot gap --table " + damaged + " --out " + picture, "fields, not 12");
  expect_usage_error("plot gap --table " + table + " --out gap.gif", "--out = 'gap.gif'");
}

TEST(CliCeiling, BadInputIsOneLineAndExitsTwo) {
  const std::pair<std::string, std::string> cases[] = {
      {"ceiling --snr-db 10 --pz 0.1 --pieces 0", "--pieces"},
      {"ceiling --snr-db 10 --pz 0.1 --pieces 2.5", "--pieces"},
      {"ceiling --snr-db 10 --pz 0.1 --pieces nan", "--pieces"},
      {"ceiling --snr-db 10 --pz 0.1 --pieces inf", "--pieces"},
      {"ceiling --snr-db 10 --pz 0.1 --pieces ''", "--pieces"},
      {"ceiling --snr-db 10 --pz 0.1 --pieces 4096", "--pieces"},
      {"ceiling --snr-db inf --pz 0.1", "--snr-db"},
      {"table --rows middle --out t.csv", "--rows"},
      {"table --rows '' --out t.csv", "--rows"},
      {"table --rows ceiling --snr-db 41 --px-over-pz-db 0 --out t.csv",
       "--snr-db = 41 is outside the valid range [-20, 40] for ceiling rows"},
      {"table --rows ceiling --snr-db 0 --px-over-pz-db 31 --out t.csv",
       "--px-over-pz-db = 31 is outside the valid range [-30, 30] for ceiling rows"},
      {"table --rows ceiling --snr-db -21 --px-over-pz-db 0 --out t.csv", "--snr-db = -21"},
      {"table --rows ceiling --snr-db 0 --px-over-pz-db nan --out t.csv", "--px-over-pz-db"},
      {"ceiling --snr-db 41 --pz 0.1", "--snr-db = 41"},
      {"ceiling --snr-db 10 --pz 1e-4", "--pz = 0.0001"},
      {"ceiling --snr-db 10 --si-correlation 0.9999", "--si-correlation = 0.9999"},
      {"ceiling --snr-db 10 --pz 0.1 --plot map.gif", "--plot = 'map.gif'"},
      {"ceiling --snr-db 10", "--pz or --si-correlation"},
  };
  for (const auto& [arguments, expected] : cases) expect_usage_error(arguments, expected);
}

}  // namespace
