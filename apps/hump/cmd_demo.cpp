// `hump demo`: the main job until the planner lands. ARoS moves from its home posture to a
// reach posture by the paper's transport direct movement (22), timed by (32)–(37); writes the
// joint trajectory, the palm path and its measures.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "human_format.hpp"
#include "hump/io/atomic_file.hpp"
#include "hump/io/input_error.hpp"
#include "hump/metrics/measures.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/trajectory/phase.hpp"
#include "hump/trajectory/timing.hpp"
#include "robot_option.hpp"

namespace hump::cli {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct DemoArgs {
  RobotChoice robot;
  std::string out_dir = "out/demo";
  // A reach forward and up, over the table (right arm); hand pre-shaped open.
  std::vector<double> target_deg = {-97.4, -85.5, 92.8, -85.6, -50.9, -41.7, 48.0, 0, 30, 30, 30};
  double rate_hz = 1000.0;
};

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    std::vector<double> col(m.col(j).data(), m.col(j).data() + m.rows());
    out.push_back(col);
  }
  return out;
}

std::vector<double> vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

nlohmann::json measures_json(const Measures& m) {
  return {{"njs", m.njs},           {"njs_chord", m.njs_chord},
          {"nmu", m.nmu},           {"ldlj", m.ldlj},
          {"sparc", m.sparc},       {"duration", m.duration},
          {"path_length", m.path_length}, {"chord_length", m.chord_length},
          {"peak_speed", m.peak_speed},   {"peak_speed_time", m.peak_speed_time}};
}

// Palm positions (m) of a dense resampling of the phase, one column per sample.
Eigen::Matrix3Xd palm_path(const Kinematics& kin, const SampledTrajectory& s) {
  KinematicsData data = kin.make_data();
  Eigen::Matrix3Xd p(3, s.samples());
  for (int i = 0; i < s.samples(); ++i) {
    kin.forward(s.q.col(i), data);
    p.col(i) = kin.point(data, kPalm);
  }
  return p;
}

int run_demo(const DemoArgs& args) {
  const RobotModel model = load_robot(args.robot);
  if (static_cast<int>(args.target_deg.size()) != model.dof())
    throw InputError("--to", 0, 0, "",
                     "found " + std::to_string(args.target_deg.size()) + " joint values, expected " +
                         std::to_string(model.dof()) + " (" + model.name + ")");
  Eigen::VectorXd target(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    target[i] = args.target_deg[i] * kDeg;
    if (target[i] < model.q_min[i] || target[i] > model.q_max[i])
      throw InputError("--to", 0, 0, "joint " + std::to_string(i + 1),
                       "found " + std::to_string(args.target_deg[i]) + " deg, expected within [" +
                           std::to_string(model.q_min[i] / kDeg) + ", " +
                           std::to_string(model.q_max[i] / kDeg) + "] deg");
  }

  // Time the direct movement (22) from rest to rest with the paper's law.
  TimingOptions timing;
  timing.q_min = model.q_min;
  timing.q_max = model.q_max;
  timing.lambda = Eigen::VectorXd::Ones(model.dof());
  timing.omega_max = model.omega_max;
  timing.alpha_max = model.alpha_max;
  const Phase draft = Phase::direct(JointState::at_rest(model.home), JointState::at_rest(target), 1.0);
  const TimingResult tr = compute_timing(draft, timing);
  if (!tr) {
    std::cerr << "demo: timing failed: " << to_string(tr.status) << "\n";
    return kExitNoSolution;
  }
  const Phase phase = draft.with_duration(tr.final_duration);
  const SampledTrajectory steps = phase.sample(tr.steps);

  // Dense resampling for the hand path and its measures.
  const int dense_steps = std::max(1, static_cast<int>(std::ceil(phase.duration() * args.rate_hz)));
  const SampledTrajectory dense = phase.sample(dense_steps);
  const Kinematics kin(model);
  const Eigen::Matrix3Xd palm = palm_path(kin, dense);
  const HandPath path(dense.t, palm);
  const Measures m = measure(path);

  nlohmann::json out;
  out["schema"] = "hump.demo/1";
  out["robot"] = model.name;
  out["units"] = {{"length", "m"}, {"angle", "rad"}, {"time", "s"}};
  out["movement"] = {
      {"name", "demo"},
      {"type", "move"},
      {"status", "ok"},
      {"timing",
       {{"steps", tr.steps}, {"duration", tr.duration}, {"initial_time_step", tr.initial_time_step},
        {"time_step", tr.time_step}, {"final_duration", tr.final_duration}, {"rounds", tr.rounds},
        {"peak_velocity", vec(tr.peak_velocity)}, {"peak_acceleration", vec(tr.peak_acceleration)}}},
      {"phases",
       {{{"name", "transport"},
         {"kind", std::string(to_string(phase.kind()))},
         {"t", vec(steps.t)},
         {"q", rows(steps.q)},
         {"qd", rows(steps.qd)},
         {"qdd", rows(steps.qdd)},
         {"palm", rows(palm_path(kin, steps))}}}},
      {"measures", measures_json(m)},
      {"measures_sampling_hz", args.rate_hz}};

  std::ostringstream csv;
  csv.precision(17);
  csv << "t,x,y,z\n";
  for (Eigen::Index i = 0; i < path.size(); ++i)
    csv << dense.t[i] << "," << palm(0, i) << "," << palm(1, i) << "," << palm(2, i) << "\n";
  write_file_atomically(args.out_dir + "/hand_path.csv", csv.str());
  write_file_atomically(args.out_dir + "/result.json", out.dump(1) + "\n");

  std::cout << "demo: " << model.name << " home → reach posture, direct movement (22)\n"
            << "  steps " << tr.steps << ", T " << seconds_text(tr.duration) << " → "
            << seconds_text(tr.final_duration) << " after " << tr.rounds << " ε_t rounds\n"
            << "  NJS " << measure_text(m.njs) << " (L = path), " << measure_text(m.njs_chord)
            << " (L = chord), NMU " << m.nmu << ", LDLJ " << measure_text(m.ldlj) << ", SPARC "
            << measure_text(m.sparc) << "\n"
            << "  palm path " << printed("%.3f", m.path_length) << " m, peak speed "
            << printed("%.3f", m.peak_speed) << " m/s at " << seconds_text(m.peak_speed_time)
            << "\n"
            << "  wrote " << args.out_dir << "/result.json and hand_path.csv\n";
  return kExitOk;
}

}  // namespace

Command add_demo_command(CLI::App& root) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* sub = root.add_subcommand(
      "demo", "Direct movement of ARoS from home to a posture: trajectory, palm path, measures");
  add_robot_options(*sub, args->robot);
  sub->add_option("-o,--out", args->out_dir, "Output folder")->capture_default_str();
  sub->add_option("--to", args->target_deg, "Target posture, one angle per joint (deg)")
      ->expected(1, 64);
  sub->add_option("--rate", args->rate_hz, "Sampling rate of the palm path (Hz)")
      ->check(CLI::Range(10.0, 100000.0))
      ->capture_default_str();
  return {sub, [args] { return run_demo(*args); }};
}

}  // namespace hump::cli
