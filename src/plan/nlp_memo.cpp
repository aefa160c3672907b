#include "nlp_memo.hpp"

#include <cstring>
#include <type_traits>
#include <variant>

namespace hump::detail {

namespace {

// Appends exact bytes: two keys are equal only when every number is bit for bit the same.
class Key {
 public:
  template <class T>
    requires std::is_arithmetic_v<T>
  Key& operator<<(T v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  Key& operator<<(const std::string& s) {
    *this << s.size();
    bytes_.append(s);
    return *this;
  }
  template <class Derived>
  Key& operator<<(const Eigen::DenseBase<Derived>& m) {
    *this << static_cast<long>(m.rows()) << static_cast<long>(m.cols());
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) *this << static_cast<double>(m(i, j));
    return *this;
  }
  Key& operator<<(const Eigen::Isometry3d& X) { return *this << X.matrix(); }
  Key& operator<<(const JointState& s) { return *this << s.q << s.qd << s.qdd; }
  Key& operator<<(const FramePoint& p) { return *this << p.frame << p.offset_F; }
  Key& operator<<(const Shape& shape) {
    *this << static_cast<int>(shape.index());
    std::visit(
        [this](const auto& s) {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, Box>) *this << s.size;
          else if constexpr (std::is_same_v<S, Cylinder>) *this << s.radius << s.height;
          else *this << s.radius;
        },
        shape);
    return *this;
  }
  Key& operator<<(const ClearanceSet& cs) {
    *this << cs.spheres().size();
    for (const CollisionSphere& s : cs.spheres()) *this << s.link << s.a << s.b << s.u << s.radius;
    *this << cs.obstacles().size();
    for (const Obstacle& o : cs.obstacles())
      *this << o.name << static_cast<int>(o.kind) << o.shape << o.X_WO;
    *this << cs.pairs().size();
    for (const ClearancePair& p : cs.pairs())
      *this << p.sphere << p.obstacle << p.clearance << p.active_until << p.other_sphere;
    *this << cs.upright().has_value();
    if (const auto& u = cs.upright()) *this << u->object << u->axis_P << u->max_tilt << u->frame;
    return *this;
  }
  Key& operator<<(const SolverOptions& o) {
    return *this << static_cast<int>(o.backend) << o.ipopt_fallback << o.tolerance
                 << o.acceptable_tolerance << o.constraint_tolerance << o.max_iterations
                 << static_cast<int>(o.hessian) << o.mu_init << o.dense_mu_init
                 << o.dense_elastic_init << o.warm_start << o.fallback_max_iterations;
  }
  std::string str() && { return std::move(bytes_); }

 private:
  std::string bytes_;
};

}  // namespace

std::string target_posture_key(const TargetPostureRequest& r, double clearance_margin,
                               const SolverOptions& solver) {
  Key k;
  k << r.phase << r.start << r.hand << r.X_WP << r.initial_arm.has_value();
  if (r.initial_arm) k << *r.initial_arm;
  k << r.clearances << clearance_margin;
  k << solver;
  return std::move(k).str();
}

std::string bounce_posture_key(const Phase& direct, const BounceSpec& s, const ClearanceSet& cs,
                               const SolverOptions& options) {
  Key k;
  k << direct.start_state() << direct.end_state() << direct.duration();
  k << s.steps << s.substeps << s.t_b << s.lambda << s.q_min << s.q_max << s.limit_margin;
  k << s.variables.map << s.variables.offset << s.start_posture << s.screening_margin;
  k << s.constraint_floor << s.floor_slack << s.working_band << s.max_working_rounds;
  k << cs << options;
  return std::move(k).str();
}

TargetPostureResult solve_target_posture_once(NlpMemo* memo, const TargetPostureRequest& request,
                                              const PlannerSettings& settings, bool& reused) {
  reused = false;
  if (!memo) return solve_target_posture(request, settings);
  std::string key = target_posture_key(request, settings.target_clearance_margin, settings.target_solver);
  if (auto it = memo->targets.find(key); it != memo->targets.end()) {
    reused = true;
    return it->second;
  }
  TargetPostureResult r = solve_target_posture(request, settings);
  memo->targets.emplace(std::move(key), r);
  return r;
}

BounceResult solve_bounce_posture_once(NlpMemo* memo, const Kinematics& kin,
                                       const ClearanceSet& clearances, const Phase& direct,
                                       const BounceSpec& spec, const SolverOptions& options,
                                       bool& reused) {
  reused = false;
  if (!memo) return solve_bounce_posture(kin, clearances, direct, spec, options);
  std::string key = bounce_posture_key(direct, spec, clearances, options);
  if (auto it = memo->bounces.find(key); it != memo->bounces.end()) {
    reused = true;
    return it->second;
  }
  BounceResult r = solve_bounce_posture(kin, clearances, direct, spec, options);
  memo->bounces.emplace(std::move(key), r);
  return r;
}

}  // namespace hump::detail
