// `hump metrics` end to end: the binary at HUMP_CLI_PATH on files in a temporary directory.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bad_csv_cases.hpp"
#include "hump/io/csv.hpp"
#include "hump/metrics/measures.hpp"
#include "synthetic_paths.hpp"

namespace hump {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class MetricsCli : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ =
        fs::temp_directory_path() / ("hump_metrics_cli_" + std::to_string(::getpid()) + "_" + name);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& file, const std::string& text) const {
    const fs::path path = dir_ / file;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path write(const std::string& file, const HandPath& path) const {
    std::ostringstream text;
    write_hand_path_csv(text, path);
    return write(file, text.str());
  }

  // Runs `hump ARGS` in dir_, capturing stdout and stderr.
  CliResult run(const std::string& args) const {
    const fs::path err_file = dir_ / "stderr.txt";
    const std::string command = "cd \"" + dir_.string() + "\" && \"" HUMP_CLI_PATH "\" " + args +
                                " 2>\"" + err_file.string() + "\"";
    CliResult result;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    char buffer[4096];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, got);
    const int status = ::pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(err_file);
    result.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
    return result;
  }

  fs::path dir_;
};

TEST_F(MetricsCli, GoodCsvPrintsTheMeasuresAsJson) {
  const HandPath path = test::straight_min_jerk(1.0, 1000.0);
  write("reach.csv", path);
  const CliResult r = run("metrics reach.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("njs").get<double>(), std::sqrt(360.0), 0.05);
  EXPECT_NEAR(j.at("njs_chord").get<double>(), std::sqrt(360.0), 0.05);
  EXPECT_EQ(j.at("nmu").get<int>(), 1);
  EXPECT_NEAR(j.at("ldlj").get<double>(), -5.322, 0.02);
  EXPECT_NEAR(j.at("sparc").get<double>(), -1.40, 0.02);
  EXPECT_NEAR(j.at("duration").get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j.at("path_length").get<double>(), 0.3, 1e-9);
  EXPECT_NEAR(j.at("peak_speed").get<double>(), 1.875 * 0.3, 1e-6);
  EXPECT_NEAR(j.at("peak_speed_time").get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j.at("samples").get<int>(), 1001);
  EXPECT_EQ(j.at("nmu_threshold").get<double>(), 0.10);
  // The printed numbers are the library's, to the last bit (CSV and JSON round-trip).
  const Measures m = measure(path);
  EXPECT_EQ(j.at("njs").get<double>(), m.njs);
  EXPECT_EQ(j.at("sparc").get<double>(), m.sparc);
}

TEST_F(MetricsCli, NmuThresholdOptionIsApplied) {
  write("lift.csv", test::transport_lift(0.14));
  const CliResult by_default = run("metrics lift.csv");
  const CliResult strict = run("metrics lift.csv --nmu-threshold 0.5");
  ASSERT_EQ(by_default.exit_code, 0) << by_default.err;
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_EQ(nlohmann::json::parse(by_default.out).at("nmu").get<int>(), 2);
  EXPECT_EQ(nlohmann::json::parse(strict.out).at("nmu").get<int>(), 1);
  EXPECT_EQ(nlohmann::json::parse(strict.out).at("nmu_threshold").get<double>(), 0.5);
}

TEST_F(MetricsCli, ReadsStandardInput) {
  write("reach.csv", test::straight_min_jerk(1.0, 200.0));
  const CliResult r = run("metrics - < reach.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("nmu").get<int>(), 1);
}

TEST_F(MetricsCli, UndefinedMeasuresAreNull) {
  // Out and back: no start–goal distance, so njs_chord is undefined.
  write("loop.csv", test::sub_movements({{0.0, 0.5, {0.1, 0, 0}}, {0.5, 0.5, {-0.1, 0, 0}}},
                                        test::uniform_times(1.0, 200.0)));
  const CliResult r = run("metrics loop.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("njs_chord").is_null());
  EXPECT_TRUE(j.at("njs").is_number());
}

TEST_F(MetricsCli, BadUsageExitsWithTwo) {
  write("reach.csv", test::straight_min_jerk(1.0, 200.0));
  EXPECT_EQ(run("metrics").exit_code, 2);
  EXPECT_EQ(run("metrics reach.csv --nmu-threshold 2").exit_code, 2);
}

TEST_F(MetricsCli, MissingFileExitsWithTwo) {
  const CliResult r = run("metrics no_such_file.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_file.csv: cannot open"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

class MetricsCliBadCsv : public MetricsCli, public testing::WithParamInterface<test::BadCsv> {};

TEST_P(MetricsCliBadCsv, ExitsWithTwoAndNamesTheLine) {
  const test::BadCsv& bad = GetParam();
  write("bad.csv", bad.text);
  const CliResult r = run("metrics bad.csv");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::string where = "bad.csv:" + std::to_string(bad.line) + ":";
  if (bad.column > 0) where += std::to_string(bad.column) + ":";
  EXPECT_NE(r.err.find(where), std::string::npos) << "expected " << where << " in: " << r.err;
  EXPECT_NE(r.err.find(bad.message_part), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(HandPathCsv, MetricsCliBadCsv, testing::ValuesIn(test::kBadCases),
                         [](const testing::TestParamInfo<test::BadCsv>& c) {
                           return std::string(c.param.name);
                         });

}  // namespace
}  // namespace hump
