#include "hump/io/trajectory_export.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "hump/io/atomic_file.hpp"
#include "hump/io/input_error.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {

namespace {

// A phase boundary takes the place of the grid instants less than half a period from it: the
// steps around a boundary stay between 1/2 and 3/2 periods. (A grid instant a few µs before a
// grasp, where the approach's deceleration stops at once, would make every jerk estimate of
// the path, and so its NJS, depend on that sliver.)
constexpr double kBoundaryGapPeriods = 0.5;
// Instants closer than this fraction of a period are one instant.
constexpr double kSameInstantPeriods = 1e-6;

std::string format_rate(double rate_hz) {
  std::array<char, 32> buffer{};
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), rate_hz);
  return std::string(buffer.data(), r.ptr);
}

// The shortest round-trip form, with a decimal point always (1.0, 2.5e-05, -0.0), so that
// every reader, YAML 1.1 included, takes it for a float. Non-finite values are `null`.
void put_float(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  std::array<char, 32> buffer{};
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  const std::string_view text(buffer.data(), static_cast<std::size_t>(r.ptr - buffer.data()));
  if (text.find('.') != std::string_view::npos) {
    out += text;
    return;
  }
  const std::size_t e = text.find('e');
  if (e == std::string_view::npos) {
    out += text;
    out += ".0";
  } else {
    out += text.substr(0, e);
    out += ".0";
    out += text.substr(e);
  }
}

// A JSON string literal, which is also a YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void put_column(std::string& out, const Eigen::MatrixXd& m, Eigen::Index j) {
  out += '[';
  for (Eigen::Index k = 0; k < m.rows(); ++k) {
    if (k > 0) out += ", ";
    put_float(out, m(k, j));
  }
  out += ']';
}

void put_names(std::string& out, const std::vector<std::string>& names) {
  out += '[';
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += ", ";
    out += quoted(names[k]);
  }
  out += ']';
}

// One point as a flow map: the same text in JSON and in YAML.
void put_point(std::string& out, const JointTrajectory& tr, Eigen::Index j) {
  out += "{\"positions\": ";
  put_column(out, tr.positions, j);
  out += ", \"velocities\": ";
  put_column(out, tr.velocities, j);
  out += ", \"accelerations\": ";
  put_column(out, tr.accelerations, j);
  out += ", \"time_from_start\": ";
  put_float(out, tr.time_from_start[j]);
  out += '}';
}

// A phase sampled at the given task-axis instants (the first may be its start, the last is
// its end): evaluated at local times clamped into [0, T], the end exactly at T.
RatePhaseSamples sample_phase(const Kinematics& kin, KinematicsData& data, const PhaseResult& phase,
                              const std::vector<double>& times) {
  const Phase& trajectory = phase.trajectory;
  const double T = trajectory.duration();
  const auto n = static_cast<Eigen::Index>(times.size());
  RatePhaseSamples s;
  s.name = phase.name;
  s.t.resize(n);
  s.q.resize(trajectory.dof(), n);
  s.qd.resize(trajectory.dof(), n);
  s.qdd.resize(trajectory.dof(), n);
  s.palm.resize(3, n);
  JointSample x;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = times[static_cast<std::size_t>(j)];
    const double local = j + 1 == n ? T : std::clamp(t - phase.start_time, 0.0, T);
    trajectory.evaluate(local, x);
    s.t[j] = t;
    s.q.col(j) = x.q;
    s.qd.col(j) = x.qd;
    s.qdd.col(j) = x.qdd;
    kin.forward(x.q, data);
    s.palm.col(j) = kin.point(data, kPalm);
  }
  return s;
}

double phase_end(const PhaseResult& phase) {
  return phase.start_time + phase.trajectory.duration();
}

}  // namespace

void check_export_rate(double rate_hz) {
  if (!(std::isfinite(rate_hz) && rate_hz > 0.0 && rate_hz <= kMaxExportRate))
    throw InputError("--rate", 0, 0, "",
                     "found " + format_rate(rate_hz) + ", expected a sampling rate in Hz in (0, " +
                         format_rate(kMaxExportRate) + "]");
}

std::vector<double> rate_instants(double start, double end, double rate_hz, bool with_start) {
  check_export_rate(rate_hz);
  const double gap = kBoundaryGapPeriods / rate_hz;
  std::vector<double> out;
  if (with_start) out.push_back(start);
  if (!(end > start)) {
    if (!with_start) out.push_back(end);
    return out;
  }
  auto grid = [rate_hz](long long k) { return static_cast<double>(k) / rate_hz; };
  long long k = static_cast<long long>(std::floor(start * rate_hz));
  while (grid(k) - start < gap) ++k;
  for (; end - grid(k) >= gap; ++k) out.push_back(grid(k));
  out.push_back(end);
  return out;
}

std::vector<RatePhaseSamples> sample_movement_at_rate(const RobotModel& robot,
                                                      const MovementResult& movement,
                                                      double rate_hz) {
  check_export_rate(rate_hz);
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  std::vector<RatePhaseSamples> out;
  for (const PhaseResult& p : movement.phases)
    out.push_back(
        sample_phase(kin, data, p, rate_instants(p.start_time, phase_end(p), rate_hz, true)));
  return out;
}

JointTrajectory sample_task_trajectory(const RobotModel& robot, const Plan& plan, double rate_hz) {
  check_export_rate(rate_hz);
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  std::vector<RatePhaseSamples> parts;
  double last = -std::numeric_limits<double>::infinity();
  const double tol = kSameInstantPeriods / rate_hz;
  for (const MovementResult& m : plan.movements) {
    if (!m.ok()) break;  // the planner stops at the first failure
    for (const PhaseResult& p : m.phases) {
      std::vector<double> times = rate_instants(p.start_time, phase_end(p), rate_hz, parts.empty());
      // The phase's start is the previous phase's end, already written.
      std::erase_if(times, [&](double t) { return t <= last + tol; });
      if (times.empty()) continue;
      last = times.back();
      parts.push_back(sample_phase(kin, data, p, times));
    }
  }
  JointTrajectory tr;
  for (int i = 0; i < robot.dof(); ++i) tr.joint_names.push_back(robot.joint_name(i));
  Eigen::Index n = 0;
  for (const RatePhaseSamples& s : parts) n += s.t.size();
  tr.time_from_start.resize(n);
  tr.positions.resize(robot.dof(), n);
  tr.velocities.resize(robot.dof(), n);
  tr.accelerations.resize(robot.dof(), n);
  Eigen::Index j = 0;
  for (const RatePhaseSamples& s : parts) {
    const Eigen::Index m = s.t.size();
    tr.time_from_start.segment(j, m) = s.t;
    tr.positions.middleCols(j, m) = s.q;
    tr.velocities.middleCols(j, m) = s.qd;
    tr.accelerations.middleCols(j, m) = s.qdd;
    j += m;
  }
  return tr;
}

std::optional<TrajectoryFormat> trajectory_format_of(const std::string& path) {
  const std::size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "yaml" || ext == "yml") return TrajectoryFormat::kYaml;
  if (ext == "json") return TrajectoryFormat::kJson;
  return std::nullopt;
}

void check_trajectory_path(const std::string& path) {
  if (!trajectory_format_of(path))
    throw InputError(
        "--trajectory", 0, 0, "",
        "found \"" + path + "\", expected a file name ending in .yaml, .yml or .json (the format)");
}

std::string trajectory_to_json(const JointTrajectory& trajectory) {
  std::string out = "{\n  \"joint_names\": ";
  put_names(out, trajectory.joint_names);
  out += ",\n  \"points\": [";
  for (Eigen::Index j = 0; j < trajectory.points(); ++j) {
    out += j == 0 ? "\n    " : ",\n    ";
    put_point(out, trajectory, j);
  }
  out += trajectory.points() == 0 ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string trajectory_to_yaml(const JointTrajectory& trajectory) {
  std::string out =
      "# hump joint trajectory (trajectory_msgs/JointTrajectory fields): positions in rad,\n"
      "# velocities in rad/s, accelerations in rad/s^2, time_from_start in s.\n"
      "joint_names: ";
  put_names(out, trajectory.joint_names);
  out += "\npoints:";
  if (trajectory.points() == 0) out += " []";
  for (Eigen::Index j = 0; j < trajectory.points(); ++j) {
    out += "\n  - ";
    put_point(out, trajectory, j);
  }
  out += '\n';
  return out;
}

void write_trajectory_file(const std::string& path, const RobotModel& robot, const Plan& plan,
                           double rate_hz) {
  check_trajectory_path(path);
  const JointTrajectory tr = sample_task_trajectory(robot, plan, rate_hz);
  write_file_atomically(path, *trajectory_format_of(path) == TrajectoryFormat::kJson
                                  ? trajectory_to_json(tr)
                                  : trajectory_to_yaml(tr));
}

}  // namespace hump
