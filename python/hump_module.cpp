// The Python module `hump`: read a scenario, plan it, sample the trajectory at a rate as NumPy
// arrays, the measures as dicts, verify, write the result document (python/README section of
// the top-level README). A thin layer over hump/hump.hpp: no planning logic here.
#include <pybind11/eigen.h>
#include <optional>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "hump/hump.hpp"
#include "hump/solve/backends.hpp"

namespace py = pybind11;

namespace {

py::dict measures_dict(const hump::Measures& m) {
  py::dict d;
  d["njs"] = m.njs;
  d["njs_chord"] = m.njs_chord;
  d["nmu"] = m.nmu;
  d["ldlj"] = m.ldlj;
  d["sparc"] = m.sparc;
  d["duration"] = m.duration;
  d["path_length"] = m.path_length;
  d["chord_length"] = m.chord_length;
  d["peak_speed"] = m.peak_speed;
  d["peak_speed_time"] = m.peak_speed_time;
  return d;
}

// A trajectory with one row per instant (NumPy's natural layout; the C++ matrices are
// dof × points).
py::dict trajectory_dict(const hump::JointTrajectory& j) {
  py::dict d;
  d["joint_names"] = j.joint_names;
  d["t"] = Eigen::VectorXd(j.time_from_start);
  d["q"] = Eigen::MatrixXd(j.positions.transpose());
  d["qd"] = Eigen::MatrixXd(j.velocities.transpose());
  d["qdd"] = Eigen::MatrixXd(j.accelerations.transpose());
  return d;
}

py::dict phase_dict(const hump::PhaseResult& p) {
  py::dict d;
  d["name"] = p.name;
  d["start_time"] = p.start_time;
  d["duration"] = p.trajectory.duration();
  d["t"] = Eigen::VectorXd(p.samples.t.array() + p.start_time);
  d["q"] = Eigen::MatrixXd(p.samples.q.transpose());
  d["qd"] = Eigen::MatrixXd(p.samples.qd.transpose());
  d["qdd"] = Eigen::MatrixXd(p.samples.qdd.transpose());
  d["palm"] = Eigen::MatrixXd(p.palm.transpose());
  d["min_clearance"] = p.min_clearance;
  return d;
}

}  // namespace

PYBIND11_MODULE(hump, m) {
  m.doc() = "hump: human-like arm-hand motion planning (SI units: m, rad, s)";
  m.attr("__version__") = HUMP_VERSION;
  py::register_exception<hump::InputError>(m, "InputError", PyExc_ValueError);
  m.def("ipopt_available", &hump::ipopt_available,
        "Whether this build has the IPOPT backend (HUMP_WITH_IPOPT).");

  py::class_<hump::Problem>(m, "Problem", "A robot, a scene, a start posture and a task.")
      .def_readonly("source", &hump::Problem::source)
      .def_property_readonly("dof", [](const hump::Problem& p) { return p.robot.dof(); })
      .def_property_readonly("joint_names",
                             [](const hump::Problem& p) {
                               std::vector<std::string> names;
                               for (int i = 0; i < p.robot.dof(); ++i)
                                 names.push_back(p.robot.joint_name(i));
                               return names;
                             })
      .def_property_readonly("start_posture",
                             [](const hump::Problem& p) { return p.start_posture; })
      .def_property_readonly("movements", [](const hump::Problem& p) {
        std::vector<std::string> names;
        for (const hump::MovementSpec& s : p.task) names.push_back(s.name);
        return names;
      });

  py::class_<hump::MovementResult>(m, "Movement", "One planned movement of a task.")
      .def_readonly("name", &hump::MovementResult::name)
      .def_property_readonly("type",
                             [](const hump::MovementResult& r) { return hump::to_string(r.type); })
      .def_property_readonly("ok", &hump::MovementResult::ok)
      .def_readonly("strategy", &hump::MovementResult::strategy)
      .def_property_readonly(
          "failure", [](const hump::MovementResult& r) { return hump::to_string(r.failure); },
          "What stopped the movement: \"none\" when it planned, else \"target_posture\", "
          "\"bounce_posture\", \"collision\", \"deadline\", ...")
      .def_readonly("failure_phase", &hump::MovementResult::failure_phase)
      .def_property_readonly("failure_nlp", &hump::MovementResult::failure_nlp)
      .def_readonly("failure_reason", &hump::MovementResult::failure_reason)
      .def_readonly("solve_ms", &hump::MovementResult::solve_ms)
      .def_property_readonly(
          "measures", [](const hump::MovementResult& r) { return measures_dict(r.measures); },
          "The palm path's measures over the phases but the retreat (the paper's convention).")
      .def_property_readonly(
          "measures_all_phases",
          [](const hump::MovementResult& r) { return measures_dict(r.measures_all_phases); })
      .def_property_readonly(
          "phases",
          [](const hump::MovementResult& r) {
            py::list phases;
            for (const hump::PhaseResult& p : r.phases) phases.append(phase_dict(p));
            return phases;
          },
          "Per phase: name, start_time, duration (s) and the planner's samples t, q, qd, qdd, "
          "palm (one row per sample).")
      .def("__repr__", [](const hump::MovementResult& r) {
        return "<hump.Movement " + r.name + (r.ok() ? " ok>" : " failed>");
      });

  py::class_<hump::Plan>(m, "Plan", "What plan() returns: one Movement per movement planned.")
      .def_property_readonly("ok", &hump::Plan::ok)
      .def_readonly("movements", &hump::Plan::movements)
      .def_readonly("solve_ms", &hump::Plan::solve_ms);

  py::class_<hump::VerifyReport>(m, "VerifyReport", "What verify() found.")
      .def_property_readonly("clean", &hump::VerifyReport::clean)
      .def_property_readonly("violations", &hump::VerifyReport::violations)
      .def_readonly("samples", &hump::VerifyReport::samples)
      .def("summary", [](const hump::VerifyReport& r) { return hump::verify_summary(r); })
      .def("to_json", [](const hump::VerifyReport& r) { return hump::verify_to_json(r); });

  m.def("read_scenario", &hump::read_scenario_file, py::arg("path"),
        "Reads and validates a scenario file (docs/scenario-file.md); raises hump.InputError "
        "with file, line, column and field.");
  m.def(
      "plan",
      [](const hump::Problem& problem, std::optional<double> deadline_ms) {
        hump::PlanOptions o;
        o.deadline_ms = deadline_ms;
        return hump::plan_task(problem, o);
      },
      py::arg("problem"), py::arg("deadline_ms") = py::none(),
      py::call_guard<py::gil_scoped_release>(),
      "Plans every movement of the task in order (stops at the first that fails); with "
      "deadline_ms, the movement under way when it passes fails with status \"deadline\".");
  m.def(
      "trajectory",
      [](const hump::Problem& problem, const hump::Plan& plan, double rate_hz) {
        return trajectory_dict(hump::sample_task_trajectory(problem.robot, plan, rate_hz));
      },
      py::arg("problem"), py::arg("plan"), py::arg("rate_hz"),
      "The planned movements as one trajectory at rate_hz: a dict of joint_names, t (s, "
      "shape (n,)), q (rad), qd (rad/s), qdd (rad/s^2), each of shape (n, dof).");
  m.def(
      "verify",
      [](const hump::Problem& problem, const hump::Plan& plan, double sample_period) {
        hump::VerifyOptions options;
        options.sample_period = sample_period;
        return hump::verify_plan(problem, plan, options);
      },
      py::arg("problem"), py::arg("plan"), py::arg("sample_period") = 1e-3,
      py::call_guard<py::gil_scoped_release>(),
      "Checks the plan on the true shapes (FCL), the joint limits, continuity and the poses "
      "(docs/verify.md).");
  m.def(
      "write_result",
      [](const std::string& path, const hump::Problem& problem, const hump::Plan& plan) {
        hump::write_result_file(path, problem, plan);
      },
      py::arg("path"), py::arg("problem"), py::arg("plan"),
      "Writes the result document (docs/result-format.md), as `hump plan -o` does.");
}
