// Joint-space states and samples shared by every phase of a movement: positions (rad) and
// their time derivatives (rad/s, rad/s², rad/s³), one entry per joint. The trajectory module
// knows nothing of robots: a joint vector is just an Eigen::VectorXd.
#pragma once

#include <Eigen/Core>

namespace hump {

/// Boundary state of a phase: what one phase hands over to the next.
struct JointState {
  Eigen::VectorXd q;    ///< positions (rad)
  Eigen::VectorXd qd;   ///< velocities (rad/s)
  Eigen::VectorXd qdd;  ///< accelerations (rad/s²)

  /// At rest at q: zero velocity and acceleration.
  static JointState at_rest(const Eigen::VectorXd& q);
  int dof() const { return static_cast<int>(q.size()); }
};

/// One instant of a phase, up to jerk.
struct JointSample {
  double t = 0.0;        ///< time since the start of the phase (s)
  Eigen::VectorXd q;     ///< rad
  Eigen::VectorXd qd;    ///< rad/s
  Eigen::VectorXd qdd;   ///< rad/s²
  Eigen::VectorXd qddd;  ///< rad/s³ (jerk)

  JointState state() const { return {q, qd, qdd}; }
};

/// One joint at one instant.
struct JointMotion {
  double q = 0.0;     ///< rad
  double qd = 0.0;    ///< rad/s
  double qdd = 0.0;   ///< rad/s²
  double qddd = 0.0;  ///< rad/s³
};

/// Samples of a phase: column j holds the instant t(j). Matrices are dof × samples.
struct SampledTrajectory {
  Eigen::VectorXd t;     ///< s
  Eigen::MatrixXd q;     ///< rad
  Eigen::MatrixXd qd;    ///< rad/s
  Eigen::MatrixXd qdd;   ///< rad/s²
  Eigen::MatrixXd qddd;  ///< rad/s³

  int samples() const { return static_cast<int>(t.size()); }
};

}  // namespace hump
