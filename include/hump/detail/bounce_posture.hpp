// The bounce posture NLP (Gulletta et al. 2021, "BP selection", (16)–(20)): the posture θ_b whose
// back-and-forth movement (14), added to the direct transport movement, keeps every clearance
// pair clear at every sample of the composite movement (23), at the least joint expense
//   min Σ_k λ_k (θ₀,k − θ_b,k)²   s.t.   θ_m ≤ T(t_i) ≤ θ_M,  g(T(t_i)) ≥ 0,  θ_m ≤ θ_b ≤ θ_M.
// The composite at sample i is q_i = d_i + s_i·(θ_b − θ₀), linear in θ_b (d_i: the direct
// movement, s_i = back_and_forth_shape(τ_i, t_b).s ≥ 0), so the joint limits (18) fold exactly
// into bounds on θ_b; only the clearances (19) are constraints, and of those only the pairs that
// a conservative displacement bound cannot rule out. Derivations: docs/bounce-posture.md.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "hump/detail/collision_set.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/plan/plan_result.hpp"
#include "hump/plan/problem.hpp"
#include "hump/plan/settings.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/solve/nlp.hpp"
#include "hump/solve/solver.hpp"
#include "hump/trajectory/phase.hpp"

namespace hump {

/// θ_b = offset + map·y: how the NLP's variables y drive the joints of the bounce posture.
/// Each row of `map` has at most one non-zero entry, and it is positive; a zero row is a
/// joint fixed at `offset`. Per movement type (paper, "Transport back-and-forth movement"):
///   move:  y = θ_b (every arm and hand joint free);
///   place: y = θ_b,arm, hand fixed at θ₀,hand (the hand holds the object);
///   pick:  y = (θ_b,arm, θ_b,fing): spread fixed at 0, the three finger flexions all = θ_b,fing.
struct BounceVariables {
  Eigen::MatrixXd map;             ///< dof × variables
  Eigen::VectorXd offset;          ///< dof (rad)
  std::vector<std::string> names;  ///< per variable: "joint 3", "fingers"

  int variables() const { return static_cast<int>(map.cols()); }
  int dof() const { return static_cast<int>(map.rows()); }
  /// θ_b for variables y (rad).
  Eigen::VectorXd posture(const Eigen::VectorXd& y) const { return offset + map * y; }
};

/// The variable map of a movement type for `robot`, bouncing from θ₀ = q0 (rad).
BounceVariables bounce_variables(const RobotModel& robot, MovementType type,
                                 const Eigen::VectorXd& q0);

/// Everything of (17)–(20) but the geometry (kinematics, clearance pairs) and the direct phase.
struct BounceSpec {
  int steps = 0;     ///< N_steps of the timing (36); the constraints apply at t_i = iT/N
  int substeps = 1;  ///< constraint samples per step (1: the paper's t_i; more: denser, a repair)
  double t_b = 0.5;  ///< (14): fraction of T at which θ_b is passed, in (0, 1)
  Eigen::VectorXd lambda;  ///< λ_k ≥ 0 of (16), size dof; empty: all 1
  Eigen::VectorXd q_min;   ///< θ_m (rad), size dof
  Eigen::VectorXd q_max;   ///< θ_M (rad), size dof
  /// Kept inside every limit (rad) — except where the direct movement itself comes closer, which
  /// the bounce cannot be blamed for: there the bound is the direct movement's own extreme.
  double limit_margin = 0.0;
  /// A repair for a composite that passed a joint limit between its samples: at each sample
  /// where the direct movement is within limit_margin of a limit, the bounce may not bring the
  /// joint nearer that limit than the direct movement is (instead of up to the limit itself).
  bool keep_from_limits = false;
  BounceVariables variables;
  /// Where IPOPT starts (θ_b, rad, size dof; mapped to y and clamped into the bounds); empty:
  /// the least-cost point. A repair loop passes its previous answer to stay in its basin.
  Eigen::VectorXd start_posture;
  /// Screening: a pair stays a constraint at a sample unless its clearance there provably
  /// exceeds this (m) for every θ_b within the bounds.
  double screening_margin = 1e-6;
  /// Extra clearance (m) demanded of every pair beyond its own, a repair margin for what
  /// happens between samples: at sample j the NLP asks g ≥ constraint_floor·min(1,
  /// 4|s_j|/max|s|) (BouncePostureProblem::floor): all of it wherever the back-and-forth
  /// term is at least a quarter of its peak (τ ∈ [0.21, 0.79] for t_b = ½), less towards the
  /// ends. There s → 0 and the composite is the direct movement, which no θ_b moves: a
  /// uniform floor made the NLP infeasible (a certificate, or the solver's local
  /// infeasibility: T1O2TY's place, random moves past a post) although the bounce could keep
  /// the pairs clear mid-way. Screening and the certificate use it too.
  double constraint_floor = 0.0;
  /// Added to every clearance row's lower bound, unscaled: solve_bounce_posture sets it to
  /// SolverOptions::constraint_tolerance, so that the solver's allowed violation still leaves
  /// g ≥ floor, and re-checks exactly that.
  double floor_slack = 0.0;
  /// Working set of solve_bounce_posture (m): IPOPT first sees only the screened pairs within
  /// this clearance at the start; after each solve every screened pair is evaluated, and if
  /// one is short the pairs within the band there join and IPOPT runs again. Infinity: every
  /// screened pair from the start (the plain formulation).
  double working_band = 0.02;
  int max_working_rounds = 12;
};

/// BounceSpec from the planner's settings: t_b, λ, limits and margin of `robot`, the map of
/// `type` at θ₀ = q0.
BounceSpec make_bounce_spec(const RobotModel& robot, const PlannerSettings& settings,
                            MovementType type, const Eigen::VectorXd& q0, int steps);

/// Why a bounce problem cannot even be posed or solved.
enum class BounceSetup {
  kOk,
  kDirectOutOfLimits,    ///< the direct movement leaves the true limits where s_i = 0 (its ends)
  kLimitsInfeasible,     ///< the folded joint-limit bounds (18) ∩ (20) are empty for some joint
  kClearanceInfeasible,  ///< some pair is short (g < floor) at a sample for every θ_b in bounds
};

/// One kept clearance constraint: pair `pair` of the ClearanceSet at constraint sample `sample`.
struct BounceConstraint {
  int sample = 0;
  int pair = 0;
};

/// The NLP (17)–(20) in the variables y of BounceVariables. Holds references to `kin` and
/// `clearances`: they must outlive the problem. The pair k applies at a sample τ only while
/// τ ≤ pairs()[k].active_until (as in check_phase). Self pairs (ClearancePair::self(), the hand
/// against the upper arm) are not constraints here: the planner's dense check of the composite
/// checks them, and a bounce that brings the hand into the upper arm fails there.
class BouncePostureProblem : public NlpProblem {
 public:
  /// `direct`: the direct transport movement (Phase::direct) over its final duration. Throws
  /// std::invalid_argument on inconsistent sizes or values (naming them).
  BouncePostureProblem(const Kinematics& kin, const ClearanceSet& clearances, const Phase& direct,
                       const BounceSpec& spec);

  // --- NlpProblem
  int num_variables() const override { return spec_.variables.variables(); }
  /// The working clearance rows first, then one upright row per interior sample when the
  /// held object is kept upright (ClearanceSet::upright()).
  int num_constraints() const override {
    return clearance_rows() + static_cast<int>(upright_samples_.size());
  }
  int clearance_rows() const { return static_cast<int>(working_.size()); }
  void bounds(Eigen::Ref<Eigen::VectorXd> x_lower, Eigen::Ref<Eigen::VectorXd> x_upper,
              Eigen::Ref<Eigen::VectorXd> g_lower,
              Eigen::Ref<Eigen::VectorXd> g_upper) const override;
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 = y0_; }
  SparsityPattern jacobian_structure() const override;
  void new_point(const Eigen::VectorXd& y) override;
  double objective() override;
  void gradient(Eigen::Ref<Eigen::VectorXd> grad) override;
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override;
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> values) override;
  std::string name() const override { return "bounce posture"; }
  std::string constraint_name(int index) const override;

  // --- Setup and screening
  BounceSetup setup() const { return setup_; }
  /// Why setup() is not kOk (joint, sample, pair, values); empty otherwise.
  const std::string& setup_message() const { return setup_message_; }
  /// Constraint samples τ_j = j/(steps·substeps), j = 0..samples()−1 (both ends included; the
  /// clearances are constrained at the interior ones only: s = 0 at the ends).
  int samples() const { return static_cast<int>(tau_.size()); }
  double tau(int sample) const { return tau_[sample]; }
  double shape(int sample) const { return shape_[sample]; }
  /// What the answer must keep beyond each pair's clearance at `sample` (m):
  /// constraint_floor·min(1, 4|s_j|/max|s|) (BounceSpec::constraint_floor).
  double floor(int sample) const { return floor_[sample]; }
  /// Folded bounds of θ_b per joint (rad): (18) at every sample ∩ (20).
  const Eigen::VectorXd& posture_lower() const { return theta_lo_; }
  const Eigen::VectorXd& posture_upper() const { return theta_hi_; }
  /// Bounds of y (rad): the folded bounds mapped to y.
  const Eigen::VectorXd& lower() const { return y_lo_; }
  const Eigen::VectorXd& upper() const { return y_hi_; }
  /// Least-cost point within the bounds (θ_b closest to θ₀): the default start.
  const Eigen::VectorXd& least_cost() const { return y_least_; }
  /// Starting point of the solve (clamped into the bounds).
  const Eigen::VectorXd& start() const { return y0_; }
  void set_start(const Eigen::VectorXd& y);
  /// The y whose posture is closest to θ_b (λ-weighted least squares; rad), unclamped.
  Eigen::VectorXd variables_of(const Eigen::VectorXd& theta_b) const;
  /// Effective joint limits the composite must respect (rad): the margined limits, relaxed to
  /// the direct movement's own extremes where it enters the margin (never past θ_m, θ_M).
  const Eigen::VectorXd& limit_lower() const { return limit_lo_; }
  const Eigen::VectorXd& limit_upper() const { return limit_hi_; }
  /// Pair–sample combinations before screening: active pairs at the interior samples.
  int candidate_constraints() const { return candidates_; }
  /// The combinations that survive screening.
  const std::vector<BounceConstraint>& screened() const { return screened_; }
  /// The NLP's constraints, as indices into screened(): all of them unless set_working_set().
  const std::vector<int>& working_set() const { return working_; }
  void set_working_set(std::vector<int> indices);
  /// The clearance g (m) of every screened combination at y.
  Eigen::VectorXd screened_clearances(const Eigen::VectorXd& y) const;
  /// screened_clearances(y) less each combination's floor(sample) (m): ≥ 0 where it holds.
  /// A combination whose lower bound (direct_clearance − displacement_at − floor) exceeds
  /// `exact_below` gets that bound instead of its value: the same verdict against any
  /// threshold ≤ exact_below, without its forward kinematics and distance.
  Eigen::VectorXd screened_excess(const Eigen::VectorXd& y,
                                  double exact_below = std::numeric_limits<double>::infinity()) const;
  /// Upper bound (m) on how far the centre of sphere `sphere` moves from its position on the
  /// direct movement at `sample` for this θ_b (≤ displacement_bound).
  double displacement_at(int sample, int sphere, const Eigen::VectorXd& theta_b) const;
  /// Upper bound (m) on how far the centre of sphere `sphere` can move away from its position
  /// on the direct movement at `sample`, over every θ_b within the bounds.
  double displacement_bound(int sample, int sphere) const;
  /// Clearance of pair `pair` at `sample` on the direct movement (m).
  double direct_clearance(int sample, int pair) const;
  /// The samples with an upright row (the interior ones, when the set has an upright
  /// constraint), and the rows' values u_z − cos(f·max_tilt) at y (≥ 0 where they hold).
  const std::vector<int>& upright_samples() const { return upright_samples_; }
  Eigen::VectorXd upright_values(const Eigen::VectorXd& y) const;

  // --- Helpers
  Eigen::VectorXd bounce_posture(const Eigen::VectorXd& y) const {
    return spec_.variables.posture(y);
  }
  /// The composite posture at a sample for bounce posture θ_b (rad).
  Eigen::VectorXd composite(int sample, const Eigen::VectorXd& theta_b) const;
  const BounceSpec& spec() const { return spec_; }

 private:
  void fold_limits();
  void map_bounds();
  void screen();
  void build_structure();
  void update_working_structure();
  int variable_of_joint(int k) const;  // the variable driving joint k, −1 if fixed
  void evaluate_jacobians();
  const BounceConstraint& working(int row) const {
    return screened_[static_cast<size_t>(working_.at(static_cast<size_t>(row)))];
  }

  const Kinematics& kin_;
  const ClearanceSet& clearances_;
  BounceSpec spec_;
  Eigen::VectorXd q0_;      // θ₀ (rad)
  Eigen::VectorXd lambda_;  // size dof
  std::vector<double> tau_, shape_, floor_;
  Eigen::MatrixXd direct_;  // dof × samples: d_j
  Eigen::VectorXd limit_lo_, limit_hi_, theta_lo_, theta_hi_, y_lo_, y_hi_, y_least_, y0_;
  BounceSetup setup_ = BounceSetup::kOk;
  std::string setup_message_;

  // Screening data: per sample, per sphere, the displacement bound (m); direct clearances.
  Eigen::MatrixXd displacement_;  // samples × spheres
  // Per sample and sphere, the displacement bound's weight per joint (displacement_weights):
  // the sphere moves at most Σ_k w_k·|s_j|·|θ_b,k − θ₀,k|. Row j·spheres + s, dof columns.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weights_;
  Eigen::MatrixXd direct_g_;      // samples × pairs (NaN where inactive)
  int candidates_ = 0;
  std::vector<BounceConstraint> screened_;
  std::vector<int> working_;
  // Per pair: the variables its Jacobian row can depend on (structural non-zeros).
  std::vector<std::vector<int>> pair_columns_;
  std::vector<int> upright_samples_;  // samples with an upright row
  std::vector<int> upright_columns_;  // the variables that turn the palm

  // Cache of the current point.
  Eigen::VectorXd y_, theta_b_;
  std::vector<int> active_samples_;         // samples with at least one working constraint
  std::vector<bool> frames_used_;           // frames the working rows read (forward())
  std::vector<KinematicsData> data_;        // per sample (only active ones are current)
  Eigen::VectorXd g_;                       // working constraints at y_
  std::vector<Eigen::RowVectorXd> g_rows_;  // dg/dθ_b of each working constraint (1 × dof)
  std::vector<Eigen::Vector3d> distance_gradients_;  // ∇d of each working row at y_
  // evaluate_jacobians' workspace: per sphere its Jacobian and the sample it is for (−1: none).
  std::vector<Eigen::Matrix3Xd> sphere_jacobians_;
  std::vector<int> sphere_jacobian_sample_;
  bool jacobian_current_ = false;
};

/// Outcome of solve_bounce_posture.
enum class BounceStatus {
  kOk,                 ///< θ_b found; every pair has g ≥ floor at every constraint sample
  kDirectOutOfLimits,  ///< see BounceSetup
  kLimitsInfeasible,   ///< no θ_b keeps the composite within the joint limits
  kInfeasible,         ///< no collision-free bounce posture (proved by the bounds, or IPOPT)
  kSolverFailed,       ///< IPOPT stopped without a solution (see solver_status)
  kRecheckFailed,      ///< IPOPT's answer leaves some pair (screened or not) short
};

/// "ok", "direct_out_of_limits", "limits_infeasible", "infeasible", "solver_failed",
/// "recheck_failed".
std::string_view to_string(BounceStatus status);

struct BounceResult {
  BounceStatus status = BounceStatus::kSolverFailed;
  std::string message;      ///< why, when not kOk
  Eigen::VectorXd theta_b;  ///< the bounce posture (rad, size dof); θ₀ when none was found
  Eigen::VectorXd y;        ///< the NLP's variables at the answer
  SolveStatus solver_status = SolveStatus::kSolverError;
  NlpRecord record;             ///< name "bounce posture", phase "transport"; totals over solves
  int solves = 0;               ///< IPOPT runs (one per working-set round)
  int constraints_before = 0;   ///< clearance constraints before screening
  int constraints_after = 0;    ///< after screening
  int constraints_working = 0;  ///< in IPOPT's last working set
  double total_ms = 0.0;        ///< wall clock of the whole call (setup, screening, solves)
  double min_clearance = 0.0;   ///< smallest g of the active pairs at the interior samples (m)
  std::string min_clearance_pair;
  double min_clearance_tau = 0.0;
  std::vector<std::string> derivative_errors;  ///< from SolverOptions::derivative_test

  explicit operator bool() const { return status == BounceStatus::kOk; }
  Bounce bounce(double t_b) const { return {theta_b, t_b}; }
};

/// Solves (17)–(20) with IPOPT over a growing working set of the screened constraints (see
/// BounceSpec::working_band) and re-checks the answer against EVERY active pair of
/// `clearances` at every constraint sample. The answer is a KKT point of the full problem: the
/// pairs left out of the last working set are all clear there, hence inactive.
BounceResult solve_bounce_posture(const Kinematics& kin, const ClearanceSet& clearances,
                                  const Phase& direct, const BounceSpec& spec,
                                  const SolverOptions& options);

/// Whether the direct movement needs a bounce (Algorithm 1, line 18): some active pair has
/// g < 0 at one of the steps·factor + 1 equally spaced instants of `direct` (factor 1: the
/// planner's N + 1 samples; the planner passes its dense_check_factor). Details in `check`.
bool direct_movement_collides(const Kinematics& kin, const ClearanceSet& clearances,
                              const Phase& direct, int steps, int factor,
                              PhaseCheck* check = nullptr);

}  // namespace hump
