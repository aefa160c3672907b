// `hump mbm ROBOT_DIR [--planners hump,rrtconnect] [--out DIR] [--scenes a,b] [--problems 1-50]
// [--goal joints|pose] [--time-limit S] [--spheres spherized|grown|cover] [--grow-rounds N]`: every MotionBenchMaker
// problem of a robot folder (URDF, SRDF, problems/<scene>_<robot>/) planned by every planner in
// one process, written to DIR as mbm.json and mbm.md (docs/mbm.md). Progress on stderr, one line
// per scene and planner. Exit 0 when the benchmark ran (planner failures are data), 2 for
// invalid input, 1 on I/O errors.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "hump/bench/mbm.hpp"
#include "hump/io/atomic_file.hpp"
#include "hump/io/input_error.hpp"
#include "hump/io/mbm_problem.hpp"

namespace hump::cli {

namespace {

struct MbmArgs {
  std::string robot_dir;
  std::string planners = "hump,rrtconnect";
  std::string out;
  std::string scenes;
  std::string problems;
  std::string goal = "joints";
  std::string spheres = "spherized";
  int grow_rounds = 3;
  double time_limit = 5.0;
  double check_period = 1e-3;
};

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  for (char ch : list + ",") {
    if (ch != ',') {
      item += ch;
      continue;
    }
    if (!item.empty()) out.push_back(item);
    item.clear();
  }
  return out;
}

int parse_int(const std::string& text, const std::string& flag) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < 1)
    throw InputError(flag, 0, 0, "", "found \"" + text + "\", expected a problem number ≥ 1");
  return v;
}

// "7" or "1-50".
std::pair<int, int> parse_range(const std::string& text) {
  if (text.empty()) return {1, std::numeric_limits<int>::max()};
  const auto dash = text.find('-');
  if (dash == std::string::npos) {
    const int k = parse_int(text, "--problems");
    return {k, k};
  }
  const int a = parse_int(text.substr(0, dash), "--problems");
  const int b = parse_int(text.substr(dash + 1), "--problems");
  if (a > b)
    throw InputError("--problems", 0, 0, "", "found " + text + ", expected FIRST-LAST with FIRST ≤ LAST");
  return {a, b};
}

int run_mbm_command(const MbmArgs& args) {
  MbmOptions o;
  o.planners = split_list(args.planners);
  const std::vector<std::string> known = bench_planner_names();
  if (o.planners.empty())
    throw InputError("--planners", 0, 0, "", "found none, expected planner names");
  for (const std::string& p : o.planners)
    if (std::find(known.begin(), known.end(), p) == known.end() ||
        std::count(o.planners.begin(), o.planners.end(), p) > 1) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--planners", 0, 0, "",
                       "found \"" + p + "\" (unknown or repeated), expected some of " + list);
    }
  if (args.goal == "joints")
    o.goal = MbmGoal::kJoints;
  else if (args.goal == "pose")
    o.goal = MbmGoal::kPose;
  else
    throw InputError("--goal", 0, 0, "", "found \"" + args.goal + "\", expected joints or pose");
  if (!(args.time_limit > 0.0) || !std::isfinite(args.time_limit))
    throw InputError("--time-limit", 0, 0, "",
                     "found " + std::to_string(args.time_limit) + ", expected seconds > 0");
  o.time_limit = args.time_limit;
  if (!(args.check_period >= 1e-5 && args.check_period <= 0.1))
    throw InputError("--check-period", 0, 0, "",
                     "found " + std::to_string(args.check_period) + ", expected seconds in [1e-5, 0.1]");
  o.check_period = args.check_period;
  o.grow_rounds = args.grow_rounds;
  MbmSpheres spheres = MbmSpheres::kSpherized;
  if (args.spheres == "cover")
    spheres = MbmSpheres::kCover;
  else if (args.spheres == "grown")
    spheres = MbmSpheres::kGrown;
  else if (args.spheres != "spherized")
    throw InputError("--spheres", 0, 0, "",
                     "found \"" + args.spheres + "\", expected spherized, grown or cover");

  const auto [first, last] = parse_range(args.problems);
  const RobotModel robot = read_mbm_robot(args.robot_dir, spheres);
  const std::vector<MbmProblemFiles> problems =
      list_mbm_problems(args.robot_dir, split_list(args.scenes), first, last);
  const std::string out =
      !args.out.empty() ? args.out
                        : (std::filesystem::path("out/mbm") / (robot.name + "_" + args.goal)).string();

  std::cerr << "mbm " << args.robot_dir << ": " << problems.size() << " problem(s), planners "
            << args.planners << ", goal " << args.goal << ", " << robot.shapes.spheres.size()
            << " spheres\n";
  // One line per scene and planner, when the scene's last problem is done.
  std::map<std::string, int> remaining;
  for (const MbmProblemFiles& p : problems) ++remaining[p.scene];
  std::map<std::pair<std::string, std::string>, std::vector<MbmRecord>> by_cell;
  // What is done so far, written after every scene: a long run that stops keeps its scenes.
  MbmResult partial;
  partial.robot = robot.name;
  partial.options = o;
  partial.machine = machine_info();
  partial.machine.command_line = "hump mbm " + args.robot_dir + " (partial)";
  const auto t0 = std::chrono::steady_clock::now();
  MbmResult result = run_mbm(robot, problems, o, [&](const MbmProblemFiles& p,
                                                      const std::vector<MbmRecord>& records) {
    for (const MbmRecord& r : records) by_cell[{r.scene, r.planner}].push_back(r);
    partial.records.insert(partial.records.end(), records.begin(), records.end());
    if (--remaining[p.scene] > 0) return;
    partial.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_file_atomically((std::filesystem::path(out) / "mbm.json").string(), mbm_json(partial));
    write_file_atomically((std::filesystem::path(out) / "mbm.md").string(), mbm_markdown(partial));
    for (const std::string& planner : o.planners) {
      const auto& cell = by_cell[{p.scene, planner}];
      int ok = 0, clean = 0;
      std::vector<double> ms;
      for (const MbmRecord& r : cell) {
        ok += r.success ? 1 : 0;
        clean += r.success && r.clean ? 1 : 0;
        ms.push_back(r.time_ms);
      }
      std::cerr << std::fixed << std::setprecision(1) << "  " << p.scene << " / " << planner
                << ": " << ok << "/" << cell.size() << " ok, clean " << clean << ", median "
                << compute_stats(ms).median << " ms\n";
    }
  });
  result.machine.command_line = "hump mbm " + args.robot_dir;
  const std::string json = mbm_json(result), md = mbm_markdown(result);
  write_file_atomically((std::filesystem::path(out) / "mbm.json").string(), json);
  write_file_atomically((std::filesystem::path(out) / "mbm.md").string(), md);
  std::cout << "wrote " << out << "/mbm.json, mbm.md\n";
  return kExitOk;
}

}  // namespace

Command add_mbm_command(CLI::App& root) {
  auto args = std::make_shared<MbmArgs>();
  CLI::App* sub = root.add_subcommand(
      "mbm", "hump and the baselines on the MotionBenchMaker problems of a URDF robot (docs/mbm.md)");
  sub->add_option("robot_dir", args->robot_dir,
                  "Robot folder: ROBOT.urdf, ROBOT.srdf, ROBOT_spherized.urdf, problems/")
      ->required();
  sub->add_option("--planners", args->planners,
                  "Comma-separated: hump, hump-ipopt, hump-dense, rrt, rrtconnect, rrtstar, prm, prmstar")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Output folder (default out/mbm/<robot>_<goal>)");
  sub->add_option("--scenes", args->scenes, "Comma-separated scenes (default: all)");
  sub->add_option("--problems", args->problems, "Problem numbers, N or FIRST-LAST (default: all)");
  sub->add_option("--goal", args->goal, "joints (the request's goal posture) or pose (its hand pose)")
      ->capture_default_str();
  sub->add_option("--time-limit", args->time_limit, "Seconds per baseline solve (> 0)")
      ->capture_default_str();
  sub->add_option("--check-period", args->check_period,
                  "Seconds between the true-geometry checks of every result (verify's sample period)")
      ->capture_default_str();
  sub->add_option("--spheres", args->spheres,
                  "The planner's spheres: spherized (ROBOT_spherized.urdf), grown (those, grown to hold "
                  "the meshes) or cover (of the meshes)")
      ->capture_default_str();
  sub->add_option("--grow-rounds", args->grow_rounds,
                  "hump re-plans a result that collides on the meshes with the colliding links' "
                  "spheres grown to hold them, at most this often (0: never)")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  return {sub, [args] { return run_mbm_command(*args); }};
}

}  // namespace hump::cli
