// The report links the viewer: its folder holds the viewer page of the same result (viewer/),
// each movement with phases links viewer/index.html#movement=N with N its index in the result,
// the experiments index links each movement the same way, and without a built bundle the report
// is still written, with a note instead of the links. A stand-in bundle keeps these independent
// of scripts/setup; the real page behind the links is opened in Chromium by viewer_browser.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/report/report.hpp"
#include "hump/report/viewer_page.hpp"

namespace hump {
namespace {

namespace fs = std::filesystem;

std::string scenario(const std::string& name) {
  return std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

int run_cli(const std::string& args, std::string* out, const std::string& env) {
  const std::string cmd = env + " " + std::string(HUMP_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) *out += buf.data();
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The #movement=N of every viewer link with this prefix, in page order.
std::vector<int> viewer_links(const std::string& html, const std::string& prefix = "") {
  std::vector<int> found;
  const std::regex link("href=\"" + prefix + "viewer/index\\.html#movement=(\\d+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link);
       it != std::sregex_iterator(); ++it)
    found.push_back(std::stoi((*it)[1].str()));
  return found;
}

// The result document embedded in a viewer page's result-data.js.
nlohmann::json embedded_result(const std::string& data_js) {
  const std::string key = "window.HUMP_RESULT_JSON = ";
  const std::size_t at = data_js.find(key);
  if (at == std::string::npos) return nullptr;
  const std::size_t end = data_js.find(";\n", at);
  const auto literal =
      nlohmann::json::parse(data_js.substr(at + key.size(), end - at - key.size()));
  return nlohmann::json::parse(literal.get<std::string>());
}

class ReportViewer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new Problem(read_scenario_file(scenario("pick_place_move")));
    plan_ = new Plan(plan_task(*problem_));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete problem_;
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hump_report_viewer_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    bundle_ = dir_ / "bundle";
    write(bundle_ / "index.html", "<!doctype html><title>stand-in viewer</title>\n");
    write(bundle_ / "viewer.js", "console.log('stand-in');\n");
    write(bundle_ / "viewer.css", "body {}\n");
    env_ = "HUMP_VIEWER_DIST='" + bundle_.string() + "'";
  }
  void TearDown() override { fs::remove_all(dir_); }
  static Problem* problem_;
  static Plan* plan_;
  fs::path dir_, bundle_;
  std::string env_;
};
Problem* ReportViewer::problem_ = nullptr;
Plan* ReportViewer::plan_ = nullptr;

TEST_F(ReportViewer, EachMovementLinksTheViewerAtItsIndexInItsOwnSection) {
  const Plan& plan = *plan_;
  ASSERT_TRUE(plan.ok());
  ASSERT_EQ(plan.movements.size(), 3u);
  ReportOptions options;
  options.viewer_bundle = bundle_.string();
  const Report r = build_report(*problem_, plan, options);
  ASSERT_EQ(viewer_links(r.html), (std::vector<int>{0, 1, 2}));
  // Link N sits in movement N's section: after its heading, before the next one.
  for (std::size_t i = 0; i < plan.movements.size(); ++i) {
    const std::size_t heading = r.html.find("\">Movement " + std::to_string(i + 1) + ": " +
                                            plan.movements[i].name + " (");
    ASSERT_NE(heading, std::string::npos) << plan.movements[i].name;
    const std::size_t link = r.html.find("#movement=" + std::to_string(i) + "\"");
    const std::size_t next = r.html.find("<h2", heading);
    EXPECT_GT(link, heading) << i;
    EXPECT_LT(link, next) << i;
  }
  EXPECT_NE(r.html.find("href=\"viewer/index.html\""), std::string::npos) << "whole task";
  EXPECT_EQ(r.html.find("No 3D viewer"), std::string::npos);

  // The page's files: the bundle as it is, and the report's own result embedded.
  std::map<std::string, std::string> files(r.viewer_files.begin(), r.viewer_files.end());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files["viewer/index.html"], read(bundle_ / "index.html"));
  EXPECT_EQ(files["viewer/viewer.js"], read(bundle_ / "viewer.js"));
  EXPECT_EQ(files["viewer/viewer.css"], read(bundle_ / "viewer.css"));
  const nlohmann::json doc = embedded_result(files["viewer/result-data.js"]);
  EXPECT_EQ(doc, nlohmann::json::parse(r.result_json));
  // Index N of a link is movements[N] of the document the viewer reads.
  ASSERT_EQ(doc["movements"].size(), plan.movements.size());
  for (std::size_t i = 0; i < plan.movements.size(); ++i)
    EXPECT_EQ(doc["movements"][i]["name"], plan.movements[i].name);

  // Written: every link's target exists in the folder.
  const fs::path out = dir_ / "report";
  write_report(out.string(), r);
  EXPECT_EQ(read(out / "viewer" / "index.html"), read(bundle_ / "index.html"));
  EXPECT_EQ(embedded_result(read(out / "viewer" / "result-data.js")), doc);
  EXPECT_TRUE(fs::is_regular_file(out / "viewer" / "viewer.js"));
}

TEST_F(ReportViewer, WithoutABundleTheReportIsWrittenWithANoteAndNoLinks) {
  ReportOptions options;
  options.viewer_bundle = (dir_ / "nowhere").string();
  const Report r = build_report(*problem_, *plan_, options);
  EXPECT_TRUE(viewer_links(r.html).empty());
  EXPECT_EQ(r.html.find("viewer/index.html"), std::string::npos);
  EXPECT_NE(r.html.find("No 3D viewer in this report: the viewer bundle is not built"),
            std::string::npos);
  EXPECT_TRUE(r.viewer_files.empty());
  const fs::path out = dir_ / "report";
  write_report(out.string(), r);
  EXPECT_TRUE(fs::is_regular_file(out / "index.html"));
  EXPECT_FALSE(fs::exists(out / "viewer"));
  // A bundle without viewer.js is not a bundle either.
  fs::remove(bundle_ / "viewer.js");
  options.viewer_bundle = bundle_.string();
  EXPECT_TRUE(build_report(*problem_, *plan_, options).viewer_files.empty());
  EXPECT_THROW(viewer_page_files("{}", "r.json", bundle_.string()), std::runtime_error);
}

TEST_F(ReportViewer, IndexLinksEachPlannedMovementInTheReportsViewer) {
  ReportOptions options;
  options.viewer_bundle = bundle_.string();
  const Report r = build_report(*problem_, *plan_, options);
  const PaperExperiment& e = paper_experiments().front();
  const ExperimentSummary with = summarize(e, "ppm", *plan_, r);
  EXPECT_TRUE(with.viewer);
  EXPECT_EQ(viewer_links(experiments_index_html({with}, false), "ppm/"),
            (std::vector<int>{0, 1, 2}));
  options.viewer_bundle = (dir_ / "nowhere").string();
  const ExperimentSummary without =
      summarize(e, "ppm", *plan_, build_report(*problem_, *plan_, options));
  EXPECT_FALSE(without.viewer);
  const std::string index = experiments_index_html({without}, false);
  EXPECT_EQ(index.find("viewer/index.html"), std::string::npos);
  EXPECT_NE(index.find("No 3D viewer"), std::string::npos);
}

TEST_F(ReportViewer, IndexShowsTheBenchmarksOnlyWhenGivenThemAndNamesThePageWithoutALink) {
  const Report r = build_report(*problem_, *plan_, ReportOptions{});
  const ExperimentSummary row = summarize(paper_experiments().front(), "ppm", *plan_, r);
  const std::string plain = experiments_index_html({row}, false);
  EXPECT_EQ(plain.find("docs/benchmarks.md"), std::string::npos);
  EXPECT_EQ(plain.find("<img"), std::string::npos);
  const std::string with = experiments_index_html({row}, false, BenchmarksSection{"b&t.svg"});
  // The page lives in the repository, outside the output folder: named, not linked.
  EXPECT_NE(with.find("<code>docs/benchmarks.md</code>"), std::string::npos);
  EXPECT_EQ(with.find("benchmarks.md\""), std::string::npos);
  EXPECT_NE(with.find("<img src=\"b&amp;t.svg\""), std::string::npos);
  EXPECT_LT(with.find("Beside RRT"), with.find("</body>"));
}

TEST_F(ReportViewer, PlanReportHoldsTheViewerAndStillWritesWithoutOne) {
  const fs::path out = dir_ / "report";
  std::string printed;
  ASSERT_EQ(run_cli("plan " + scenario("move_free") + " --report '" + out.string() + "' -q",
                    &printed, env_),
            0)
      << printed;
  const std::string html = read(out / "index.html");
  EXPECT_EQ(viewer_links(html), std::vector<int>{0});
  EXPECT_EQ(read(out / "viewer" / "index.html"), read(bundle_ / "index.html"));
  EXPECT_EQ(embedded_result(read(out / "viewer" / "result-data.js")),
            nlohmann::json::parse(read(out / "result.json")));

  const fs::path bare = dir_ / "bare";
  printed.clear();
  ASSERT_EQ(run_cli("plan " + scenario("move_free") + " --report '" + bare.string() + "' -q",
                    &printed, "HUMP_VIEWER_DIST='" + (dir_ / "nowhere").string() + "'"),
            0)
      << printed;
  EXPECT_TRUE(viewer_links(read(bare / "index.html")).empty());
  EXPECT_NE(read(bare / "index.html").find("No 3D viewer"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(bare / "task_speed.svg"));
  EXPECT_FALSE(fs::exists(bare / "viewer"));
}

TEST_F(ReportViewer, ExperimentsIndexLinksReportsThatLinkTheViewer) {
  const fs::path out = dir_ / "experiments";
  std::string printed;
  ASSERT_EQ(run_cli("experiments --out '" + out.string() + "' --only move_free --no-wall-clock -q",
                    &printed, env_),
            0)
      << printed;
  const std::string index = read(out / "index.html");
  EXPECT_NE(index.find("href=\"move_free/index.html\""), std::string::npos);
  EXPECT_EQ(viewer_links(index, "move_free/"), std::vector<int>{0});
  const fs::path report = out / "move_free";
  EXPECT_EQ(viewer_links(read(report / "index.html")), std::vector<int>{0});
  EXPECT_TRUE(fs::is_regular_file(report / "viewer" / "index.html"));
  EXPECT_EQ(embedded_result(read(report / "viewer" / "result-data.js"))["movements"].size(), 1u);
}

}  // namespace
}  // namespace hump
