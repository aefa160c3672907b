// Shared between the report's source files; not installed.
#pragma once

#include <string>

#include "hump/metrics/measures.hpp"
#include "hump/report/hand_samples.hpp"
#include "hump/report/report.hpp"

namespace hump::detail {

/// The analysed stretch of a pick → place pair with the curves its figures show.
struct AvoidanceData {
  HandSamples samples;
  PathComponents components;
  Eigen::VectorXd torsion;
  AvoidanceAnalysis analysis;
};

AvoidanceData avoidance_data(const RobotModel& robot, const Plan& plan, int movement,
                             double rate_hz);

/// Figures; t0 (s) is subtracted from the task clock. A task figure labels phases T/A/R and
/// adds the movements' names in a second strip.
Plot position_plot(const HandSamples& s, const std::string& title, double t0, bool task_figure);
Plot speed_plot(const HandSamples& s, const std::string& title, double t0, bool task_figure);
Plot components_plot(const AvoidanceData& d, const std::string& title);
Plot torsion_plot(const AvoidanceData& d, const std::string& title);

/// Number formatting for the tables: fixed decimals, "—" for NaN.
std::string fixed(double v, int decimals);

/// The page's CSS, shared by the report and the experiments index.
const char* report_css();

}  // namespace hump::detail
