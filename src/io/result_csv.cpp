// The per-movement CSV files of `hump plan --csv DIR` (docs/result-format.md, "CSV files").
#include <array>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <limits>

#include "hump/io/atomic_file.hpp"
#include "hump/io/result_json.hpp"
#include "hump/io/trajectory_export.hpp"

namespace hump {

namespace {

void put_number(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

// Movement names from scenario files are already safe (scenario_file.cpp); plans built in
// code may hold anything.
std::string file_stem(const std::string& name) {
  std::string out = name.empty() ? std::string("movement") : name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return out;
}

// The planner's samples of a phase, t moved onto the task's time axis.
RatePhaseSamples planner_samples(const PhaseResult& p) {
  RatePhaseSamples s;
  s.name = p.name;
  s.t = p.samples.t.array() + p.start_time;
  s.q = p.samples.q;
  s.qd = p.samples.qd;
  s.qdd = p.samples.qdd;
  s.palm = p.palm;
  return s;
}

std::string joints_csv(const RobotModel& robot, const std::vector<RatePhaseSamples>& phases) {
  const Eigen::Index dof = phases.front().q.rows();
  std::string out = "t,phase";
  for (const char* prefix : {"q_", "qd_", "qdd_"})
    for (Eigen::Index k = 0; k < dof; ++k) {
      // Appends only: GCC 12 warns falsely (-Wrestrict) on `"literal" + string`.
      out += ',';
      out += prefix;
      out += robot.joint_name(static_cast<int>(k));
    }
  out += '\n';
  for (const RatePhaseSamples& s : phases)
    for (Eigen::Index i = 0; i < s.t.size(); ++i) {
      put_number(out, s.t[i]);
      out += ',';
      out += s.name;
      for (const Eigen::MatrixXd* values : {&s.q, &s.qd, &s.qdd})
        for (Eigen::Index k = 0; k < values->rows(); ++k) {
          out += ',';
          put_number(out, (*values)(k, i));
        }
      out += '\n';
    }
  return out;
}

// Samples closer in time than this to the previous one are the same instant: a phase's
// first sample repeats the previous phase's last (the palm does not move in between).
constexpr double kSameInstant = 1e-9;  // s

std::string palm_csv(const std::vector<RatePhaseSamples>& phases) {
  std::string out = "t,x,y,z\n";
  double last_t = -std::numeric_limits<double>::infinity();
  for (const RatePhaseSamples& s : phases)
    for (Eigen::Index i = 0; i < s.t.size() && i < s.palm.cols(); ++i) {
      const double t = s.t[i];
      if (t - last_t < kSameInstant) continue;
      last_t = t;
      put_number(out, t);
      for (Eigen::Index k = 0; k < 3; ++k) {
        out += ',';
        put_number(out, s.palm(k, i));
      }
      out += '\n';
    }
  return out;
}

}  // namespace

std::vector<std::string> write_result_csv(const std::string& dir, const Problem& problem,
                                          const Plan& plan, const CsvOptions& options) {
  namespace fs = std::filesystem;
  if (options.rate_hz) check_export_rate(*options.rate_hz);
  std::vector<std::string> written;
  for (const MovementResult& m : plan.movements) {
    if (m.phases.empty()) continue;
    std::vector<RatePhaseSamples> phases;
    if (options.rate_hz) {
      phases = sample_movement_at_rate(problem.robot, m, *options.rate_hz);
    } else {
      for (const PhaseResult& p : m.phases) phases.push_back(planner_samples(p));
    }
    const std::string stem = (fs::path(dir) / file_stem(m.name)).string();
    write_file_atomically(stem + "_joints.csv", joints_csv(problem.robot, phases));
    written.push_back(stem + "_joints.csv");
    write_file_atomically(stem + "_palm.csv", palm_csv(phases));
    written.push_back(stem + "_palm.csv");
  }
  return written;
}

}  // namespace hump
