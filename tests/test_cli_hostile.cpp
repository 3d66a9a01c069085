// The tool run as a hostile (or careless) user would: file names that try to reach gnuplot or
// the shell, outputs that are devices or full disks, journals edited by hand, inputs that used to
// hang or print infinities, and flags that used to be ignored or misnamed. Each case was a real
// failure before it was fixed; the test names say which.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using modjscc::test::CliRun;
using modjscc::test::expect_usage_error;
using modjscc::test::has_lines;
using modjscc::test::lines;
using modjscc::test::read_file;
using modjscc::test::run_cli;
using modjscc::test::run_cli_until_killed;

// `text` as one shell word.
std::string shell_word(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A fresh, empty folder for one test.
fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::path(testing::TempDir()) / ("modjscc_hostile_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The files directly in `folder`, by name.
std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Exit 1 (a failure, not a usage error) with one line that gives the system's reason.
void expect_write_failure(const CliRun& r, const std::string& what, const std::string& reason) {
  EXPECT_EQ(r.status, 1) << what << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << what << "\n" << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << what << "\n" << r.err;
}

// ---------------------------------------------------------------------------------------------
// Security and files.

const std::vector<std::string> hostile_names = {
    "h'; system('touch X'); y='",  // a gnuplot command smuggled into a quoted name
    "it's",
    "say \"hi\"",
    "a;b",
    "$HOME",
    "back\\slash",
    "new\nline",
    "two words",
    "Zürich-λ",
};

TEST(CliHostile, PictureNamesReachNoProgramAndLandWhereAsked) {
  for (const std::string& stem : hostile_names) {
    const fs::path folder = fresh_folder("names");
    const std::string horizon = (folder / (stem + ".png")).string();
    const CliRun h = run_cli("horizon --horizon 3 --plot " + shell_word(horizon) + " --out " +
                             shell_word((folder / (stem + ".csv")).string()));
    ASSERT_EQ(h.status, 0) << stem << "\n" << h.err;
    const std::string plot = (folder / (stem + "_sdr.svg")).string();
    const CliRun p =
        run_cli("plot sdr --si-correlation 0.9 --snr-db 5 --quiet --out " + shell_word(plot));
    ASSERT_EQ(p.status, 0) << stem << "\n" << p.err;
    EXPECT_FALSE(read_file(horizon).empty()) << stem;
    EXPECT_NE(read_file(plot).find("<svg"), std::string::npos) << stem;
    // Exactly the files asked for: no X from an injected command, no temporary left over.
    EXPECT_EQ(names_in(folder),
              (std::vector<std::string>{stem + ".csv", stem + ".gp", stem + ".png",
                                        stem + "_sdr.csv", stem + "_sdr.gp", stem + "_sdr.svg"}))
        << stem;
    EXPECT_FALSE(fs::exists("X")) << stem;
  }
  const fs::path folder = fresh_folder("figure_folder") / hostile_names[0];
  const CliRun r =
      run_cli("reproduce fig3 --runs 2 --horizon 2 --quiet --out " + shell_word(folder.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(read_file((folder / "fig3.png").string()).empty());
  EXPECT_FALSE(fs::exists(folder.parent_path() / "X"));
}

TEST(CliHostile, DevicesFifosAndLinksAreNeverReplaced) {
  const std::string sdr = "sdr --snr-db 10 --pz 0.1 --alpha 0 --beta 1.6 --delta 2.2 --json";
  expect_write_failure(run_cli(sdr + " --out /dev/full"), "--out /dev/full",
                       "No space left on device");
  struct stat info;
  ASSERT_EQ(::stat("/dev/full", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/full is still a device";
  EXPECT_EQ(run_cli(sdr + " --out /dev/null").status, 0);
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  // A FIFO is written through, and stays a FIFO.
  const fs::path folder = fresh_folder("fifo");
  const std::string fifo = (folder / "pipe").string(), copy = (folder / "copy").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const CliRun through = run_cli(sdr + " --out " + fifo, "(cat " + fifo + " > " + copy + " &) ; ");
  ASSERT_EQ(through.status, 0) << through.err;
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  for (int i = 0; i < 100 && read_file(copy).empty(); ++i) ::usleep(20000);
  EXPECT_NE(read_file(copy).find("\"sdr\": "), std::string::npos);
  // A link is followed: its target gets the output, the link stays a link.
  const std::string target = (folder / "target.json").string(), link = (folder / "link").string();
  std::ofstream(target) << "old";
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  ASSERT_EQ(run_cli(sdr + " --out " + link).status, 0);
  ASSERT_EQ(::lstat(link.c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
  EXPECT_NE(read_file(target).find("\"sdr\": "), std::string::npos);
}

TEST(CliHostile, LostOutputIsAFailureWithTheReason) {
  const char* commands[] = {
      "sdr --snr-db 10 --pz 0.1 --alpha 0 --beta 1.6 --delta 2.2",
      "bounds --alpha 0 --beta 1 --delta 3 --json",
      "simulate --scheme linear --runs 4 --horizon 3 --quiet",
      "horizon --horizon 3",
      "--help",
      "sdr --help",
  };
  for (const char* command : commands)
    expect_write_failure(run_cli(std::string(command) + " > /dev/full"), command,
                         "cannot write to standard output: No space left on device");
  // A file that cannot grow (RLIMIT_FSIZE, as a full disk): the reason, and no temporary left.
  const fs::path folder = fresh_folder("full_disk");
  const std::string out = (folder / "costs.csv").string();
  expect_write_failure(
      run_cli("simulate --scheme linear --runs 4 --horizon 400 --quiet --out " + out,
              "trap '' XFSZ; ulimit -f 1; "),
      "--out beyond the size limit", "File too large");
  EXPECT_EQ(names_in(folder), std::vector<std::string>{}) << "no costs.csv, no costs.csv.tmp.*";
}

TEST(CliHostile, BadOutputPathsAreRefusedBeforeAnyWork) {
  const fs::path folder = fresh_folder("paths");
  expect_usage_error("table --snr-db 0 --px-over-pz-db 0 --out " + folder.string(),
                     "--out = '" + folder.string() + "' is a folder");
  expect_usage_error("table --snr-db 0 --px-over-pz-db 0 --out ''", "--out = '' is empty");
  expect_usage_error("simulate --scheme linear --out /nonexistent/x.csv",
                     "--out = '/nonexistent/x.csv' is in a folder that does not exist");
  expect_usage_error("horizon --horizon 3 --plot /nonexistent/x.png", "--plot = ");
  expect_usage_error(
      "sdr --snr-db 10 --pz 0.1 --alpha 0 --beta 1.6 --delta 2.2 --out " + folder.string(),
      "is a folder");
  expect_usage_error("reproduce fig3 --out /dev/null", "--out = '/dev/null' is not a folder");
  EXPECT_EQ(names_in(folder), std::vector<std::string>{}) << "no journal, no output";
}

TEST(CliHostile, AnEditedJournalRowIsComputedAgain) {
  const fs::path folder = fresh_folder("journal");
  const std::string full = (folder / "full.csv").string(),
                    resumed = (folder / "resumed.csv").string();
  const std::string args = "table --snr-db 0:20:10 --px-over-pz-db 0:20:10 --quiet --out ";
  const std::string env = "SOURCE_DATE_EPOCH=1765600000 OMP_NUM_THREADS=1";
  ASSERT_EQ(run_cli(args + full, env).status, 0);
  ASSERT_NE(run_cli_until_killed(args + resumed, has_lines(resumed + ".partial", 4), env), -1);
  // Change a digit of the first finished row, as a hand edit or a bad disk would.
  std::string journal = read_file(resumed + ".partial");
  const std::size_t row = journal.find('\n', journal.find('\n') + 1) + 1;
  const std::size_t digit = journal.find_first_of("123456789", journal.find(",lattice,", row) + 9);
  ASSERT_NE(digit, std::string::npos) << journal;
  journal[digit] = journal[digit] == '9' ? '8' : static_cast<char>(journal[digit] + 1);
  std::ofstream(resumed + ".partial", std::ios::binary) << journal;
  const CliRun r = run_cli(args + resumed, env);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("damaged"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(resumed), read_file(full)) << "the edited row was not copied";
}

TEST(CliHostile, AnEditedSimulationCheckpointIsRefused) {
  const fs::path folder = fresh_folder("checkpoint");
  const std::string out = (folder / "costs.csv").string();
  const std::string args = "simulate --scheme linear --runs 9000 --horizon 20 --quiet --out " + out;
  ASSERT_NE(run_cli_until_killed(args, "-s " + out + ".partial"), -1);
  std::string checkpoint = read_file(out + ".partial");
  ASSERT_FALSE(checkpoint.empty());
  checkpoint[checkpoint.find('\n') + 1] = '7';  // the run count
  std::ofstream(out + ".partial", std::ios::binary) << checkpoint;
  const CliRun r = run_cli(args);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("damaged"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------------
// Hangs and unbounded work: each finishes fast or is refused.

TEST(CliHostile, InputsThatHungFinishOrAreRefused) {
  const CliRun kz = run_cli("plot sdr --si-correlation 0.9 --snr-db -300 --quiet --out " +
                            (fresh_folder("kz") / "kz.svg").string());
  EXPECT_EQ(kz.status, 0) << kz.err;  // was ~1e16 iterations in Kochman-Zamir's decoder
  expect_usage_error("sdr --snr-db 10 --pz 1 --alpha 0 --beta 1 --delta 0.01 --normalize",
                     "cells in play at once");
  const CliRun alpha =
      run_cli("sdr --snr-db 10 --pz 0.1 --alpha 1e6 --beta 1.6 --delta 2.2 --json");
  ASSERT_EQ(alpha.status, 0) << alpha.err;  // time grew with |alpha|
  expect_usage_error("sdr --snr-db 10 --pz 0.1 --alpha 1e8 --beta 1.6 --delta 2.2",
                     "--alpha = 1e+08 is outside the valid range [-1e+06, 1e+06]");
  expect_usage_error("bounds --snr-db 80 --sigma-z2 1e-8",
                     "--snr-db = 80 is outside the valid range [-300, 40] when the encoder is "
                     "optimized");
  expect_usage_error("sdr --input /dev/zero", "/dev/zero:1: the line is longer than 65536 bytes");
  // Found by the fuzz campaign: 26 s with hundreds of cells alike to the channel at every e (a
  // steep slope, weak SI); the engine's work budget refuses it in about 2 s.
  expect_usage_error("sdr --pz 5.41 --delta 0.0537 --snr-db 34.9 --alpha 1.6 --beta 1e6",
                     "cell and pair evaluations (many cells alike to the channel at once): "
                     "outside supported range");
  expect_usage_error("table --snr-db -300:40:0.001 --px-over-pz-db -300:60:0.001 --out x.csv",
                     "more than 10000000");
}

TEST(CliHostile, ABatchRunsOnEveryCoreAndKeepsItsOrder) {
  const fs::path folder = fresh_folder("batch");
  const std::string points = (folder / "points.csv").string();
  std::ofstream csv(points);
  csv << "snr_db,pz,alpha,beta,delta\n";
  for (int i = 0; i < 40; ++i) csv << i - 5 << "," << 0.05 + 0.01 * i << ",0.2,1.4,2.6\n";
  csv.close();
  const CliRun one = run_cli("sdr --input " + points, "OMP_NUM_THREADS=1");
  const CliRun two = run_cli("sdr --input " + points, "OMP_NUM_THREADS=2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(lines(one.out), 41);
  const CliRun single =
      run_cli("sdr --snr-db 30 --pz 0.4 --alpha 0.2 --beta 1.4 --delta 2.6 --json");
  const std::string sdr = single.out.substr(single.out.find("\"sdr\": ") + 7);
  EXPECT_NE(one.out.find("," + sdr.substr(0, sdr.find(',')) + ","), std::string::npos)
      << "row 36 (SNR 30 dB) is the single call's SDR";
}

// ---------------------------------------------------------------------------------------------
// Wrong answers with exit 0: now right, or refused.

TEST(CliHostile, InfinitiesAreNeverPrintedAsAnswers) {
  const std::string encoder = " --alpha 0 --beta 1.6 --delta 2.2";
  const std::pair<std::string, std::string> cases[] = {
      {"sdr --snr 1e-309 --pz 0.1" + encoder, "--snr = 1e-309"},
      {"sdr --snr-db 10 --pz 1e-310" + encoder, "--pz = 1e-310"},
      {"sdr --snr-db 10 --px 1.8e308 --pz 1" + encoder, "--px = '1.8e308' is beyond the largest"},
      {"sdr --snr-db 10 --px 1.7e308 --pz 1" + encoder, "--px = 1.7e+308 is outside"},
      {"sdr --snr 1 --pz 1e308" + encoder, "--pz = 1e+308"},
      {"bounds --q 1e155", "--q = 1e+155"},
      {"plot sdr --pz 1e-320 --out x.png", "--pz = 9.99989e-321"},
      {"simulate --scheme linear --sigma-z2 1e-320", "--sigma-z2 = 9.99989e-321"},
      {"simulate --scheme linear --sigma-w2 1e-300", "--sigma-w2 = 1e-300"},
      {"sdr --snr-db 10 --pz 0.1 --alpha 1e300 --beta 1 --delta 1", "--alpha = 1e+300"},
      {"sdr --snr-db 10 --pz 0.1" + encoder + " --relative-tolerance 1.1e-14",
       "--relative-tolerance = 1.1e-14 is outside the valid range [1e-13, 0.1]"},
  };
  for (const auto& [arguments, expected] : cases) expect_usage_error(arguments, expected);
}

TEST(CliHostile, TheOptimumIsSoughtWhereTheSiPutsIt) {
  const CliRun r = run_cli("optimize --snr-db 40 --pz 1e-6 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  // Before, "converged" at the search's bound Delta = 0.1 with 71.2 dB, 10 dB short of the
  // encoder (0.0268, 115.5, 0.03) at 81.3 dB.
  const double sdr_db = std::stod(r.out.substr(r.out.find("\"sdr_db\": ") + 10));
  const double delta = std::stod(r.out.substr(r.out.find("\"delta\": ") + 9));
  EXPECT_GT(sdr_db, 81.3) << r.out;
  EXPECT_LT(delta, 0.05) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"converged\""), std::string::npos) << r.out;
}

// ---------------------------------------------------------------------------------------------
// Bad input accepted or misreported.

TEST(CliHostile, NoValueIsSilentlyIgnoredOrMisread) {
  for (const char* command : {"bounds", "horizon --horizon 3", "simulate --scheme linear"})
    expect_usage_error(std::string(command) + " --sigma-z2 nan", "--sigma-z2 = nan");
  expect_usage_error("bounds --alpha nan --beta nan --delta nan", "--alpha = nan");
  const char* number_flags[] = {
      "--snr-db",         "--px", "--pz", "--alpha", "--beta", "--delta", "--relative-tolerance",
      "--si-correlation", "--snr"};
  for (const char* flag : number_flags)
    expect_usage_error(std::string("sdr ") + flag + " ''",
                       std::string(flag) + " = '' is not a decimal number");
  const char* control_flags[] = {"--lambda", "--sigma-w2", "--snr-db",         "--q",
                                 "--r",      "--sigma-z2", "--si-correlation", "--reference"};
  for (const char* flag : control_flags)
    expect_usage_error(std::string("simulate --scheme tracking ") + flag + " ''",
                       std::string(flag) + " = '' is not a decimal number");
  expect_usage_error("simulate --scheme linear --seed -1", "--seed = '-1' is not an integer");
  expect_usage_error("simulate --scheme linear --runs 0x10", "--runs = '0x10' is not an integer");
  expect_usage_error("sdr --snr-db 0x10 --pz 1 --alpha 0 --beta 1 --delta 2",
                     "--snr-db = '0x10' is not a decimal number");
  expect_usage_error("bounds --normalize", "--normalize rescales given coefficients");
  expect_usage_error("simulate --scheme linear --encoder linear",
                     "--encoder is not read by --scheme linear");
  expect_usage_error("simulate --scheme uncertain --mse-update authors",
                     "--mse-update is not read by --scheme uncertain");
  expect_usage_error("simulate --scheme modulo --scaling random",
                     "--scaling is not read by --scheme modulo");
}

TEST(CliHostile, SdrOutAndBatchHonourEveryFlag) {
  const fs::path folder = fresh_folder("sdr_out");
  const std::string summary = (folder / "summary.txt").string();
  ASSERT_EQ(
      run_cli("sdr --snr-db 10 --pz 0.1 --alpha 0 --beta 1.6 --delta 2.2 --out " + summary).status,
      0);
  EXPECT_NE(read_file(summary).find("modjscc sdr: modulo encoder"), std::string::npos);
  const std::string points = (folder / "points.csv").string();
  std::ofstream(points)
      << "\xEF\xBB\xBF\"snr_db\",pz,alpha,beta,\"delta\"\n10,0.1,0.75,-1.18,3.2\n";
  const CliRun batch =
      run_cli("sdr --input " + points + " --px 2 --representative centroid --json");
  ASSERT_EQ(batch.status, 0) << batch.err;
  EXPECT_EQ(lines(batch.out), 1) << "one JSON line per row";
  EXPECT_NE(batch.out.find("\"px\": 2, \"pz\": 0.1, \"representative\": \"centroid\""),
            std::string::npos)
      << batch.out;
  std::ofstream(points) << "snr_db,pz,alpha,beta,delta\n";
  expect_usage_error("sdr --input " + points, "has a header but no rows");
  std::ofstream(points) << "snr_db,pz,alpha,beta,delta,pz\n10,0.1,0,1,2,0.2\n";
  expect_usage_error("sdr --input " + points, "the header names column 'pz' twice");
  std::ofstream(points) << "snr_db,pz,alpha,beta,delta\n10,0.1,0,1,2\n10,1,0,1,0.001\n";
  expect_usage_error("sdr --input " + points, points + ":3: delta = 0.001 partitions");
  expect_usage_error("sdr --input " + points + " --snr-db 3",
                     "--snr-db comes from the --input file");
}

TEST(CliHostile, ErrorsNameTheFlagTheUserTyped) {
  const std::string encoder = " --alpha 0 --beta 1.6 --delta 2.2";
  const std::pair<std::string, std::string> cases[] = {
      {"sdr --snr-db 10 --pz nan" + encoder, "--pz = nan"},
      {"sdr --snr nan --pz 1" + encoder, "--snr = nan"},
      {"sdr --snr-db 1e300 --pz 1" + encoder,
       "--snr-db = 1e+300 is outside the valid range [-300, 300]"},
      {"bounds --sigma-z2 1e300", "--sigma-z2 = 1e+300"},
      {"sdr --snr-db 10 --px 1e-320 --pz 1" + encoder, "--px = 9.99989e-321"},
      {"sdr --snr-db 10 --pz 1 --alpha 0 --beta 0 --delta 2 --normalize",
       "the given --alpha and --beta send nothing (E[A^2] = 0): --normalize cannot rescale them"},
      {"simulate --scheme linear --lambda 1e6", "--lambda = 1e+06 is outside the valid range"},
  };
  for (const auto& [arguments, expected] : cases) expect_usage_error(arguments, expected);
  const fs::path folder = fresh_folder("runs") / "figures";
  expect_usage_error("reproduce fig3 --runs 0 --out " + folder.string(),
                     "--runs = 0 is outside the valid range [2, 16777216]");
  EXPECT_FALSE(fs::exists(folder)) << "no empty folder left behind";
}

}  // namespace
