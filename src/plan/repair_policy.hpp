// The planner's repair policy: what it plans again, and how, when a movement fails. The paper's
// Algorithm 1 plans each phase once; these layers, innermost first, are where hump departs
// from it, each only after the layer inside it has given up:
//
//   1. bounce repair (plan_transport, planner.cpp): a bounce posture whose composite movement
//      fails the dense check is solved again with constraints between its samples and a
//      small margin, from the previous answer; an approach or retreat that misses a
//      clearance narrowly gets a bounce posture too (plan_linear_phase);
//   2. target posture restarts and choices (target_choice.cpp): a target posture NLP that
//      ends infeasible is solved again from home and mid-range; when the paper's target
//      posture or a phase after it fails, target postures from seeds over the arm's
//      redundancy are tried, cheapest first;
//   3. transport margin (plan_task.cpp): a transport whose direct movement falls short of a
//      clearance near its end, where no bounce can help, is planned again with its target
//      posture kept further off;
//   4. via-postures (plan_task.cpp): a transport that still has no clear bounce goes through
//      via-postures along a guide path (docs/via-postures.md), when the settings allow it;
//   5. from rest (plan_task.cpp): a movement that fails while starting with the previous
//      retreat's end velocity is planned again from rest, the previous retreat ending at rest.
//
// Every layer is deterministic: the same problem gives the same plan.
#pragma once

namespace hump::detail::repair {

// --- 1. bounce repair
/// Bounce NLPs per transport: the first and up to three repairs, each one NLP more.
inline constexpr int kBounceAttempts = 4;
/// The bounce NLP's constraints between samples grow by this factor per repair: the dip of
/// a clearance between two samples shrinks with the square of their spacing.
inline constexpr int kBounceSubstepGrowth = 4;
/// ... up to this many per step: the NLP's constraint count grows with them.
inline constexpr int kBounceMaxSubsteps = 16;
/// m added to the bounce NLP's constraint floor per repair, with the dense check's shortfall
/// over kBounceShortfallDivisor: what the same dip would be at the new, ×4 denser spacing.
/// Larger margins sent IPOPT to far, worse bounce postures.
inline constexpr double kBounceFloorStep = 0.002;
inline constexpr double kBounceShortfallDivisor = kBounceSubstepGrowth * kBounceSubstepGrowth;

/// m: an approach or retreat short of a clearance by no more than this gets a bounce posture
/// (of 200 random tasks, the 0.05–0.9 mm misses cleared; none of the 5–15 mm ones did).
inline constexpr double kLinearBounceShortfall = 0.002;
/// Iterations of the dense solver for such a bounce posture (no IPOPT fallback: its infeasible
/// solves there ran 67–167 s), its attempts (the first and one repair), and how many such NLPs
/// one movement may solve per phase name over all its target postures.
inline constexpr int kLinearBounceIterations = 300;
inline constexpr int kLinearBounceAttempts = 2;
inline constexpr int kLinearBounceNlps = 4;

// --- 2. target posture choices
/// Target postures the planner tries for one required palm pose, at most this many from seeds
/// after the first: each costs an NLP and, for a pick or place, the phases that follow it.
inline constexpr int kMaxSeededTargets = 6;

// --- 3. transport margin
/// Plans again with a wider transport margin at most this often: each retry solves the
/// movement's NLPs again.
inline constexpr int kMarginRetries = 2;
/// m kept off the clearances per retry beyond what the direct movement lacked: the same room
/// for the interpolation and the NLPs' tolerances as the bounce repair's floor step.
inline constexpr double kMarginStep = 0.002;
/// m: the retries stop before the transport margin passes this; a target posture kept that
/// far off its clearances is no longer near the one the paper's NLP asks for.
inline constexpr double kMaxTransportMargin = 0.05;

}  // namespace hump::detail::repair
