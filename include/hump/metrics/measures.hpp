// Smoothness and regularity measures of a sampled hand path: the paper's NJS (38) and NMU,
// hand torsion (39) and the transport / lift-descend decomposition (40)–(41), plus two modern
// smoothness measures, LDLJ and SPARC. Definitions, conventions and measured test vectors:
// docs/metrics.md. All values in SI units (m, s); dimensionless measures say so.
#pragma once

#include <Eigen/Core>

#include "hump/metrics/hand_path.hpp"

namespace hump {

/// Length of the sampled path: sum of the segment lengths between samples (m).
double path_length(const HandPath& path);
/// Straight start–goal distance |p_end − p_start| (m).
double chord_length(const HandPath& path);
/// ∫ |d³p/dt³|² dt by the trapezoid rule (m²/s⁵).
double squared_jerk_integral(const HandPath& path);

/// Normalized Jerk Score (paper eq. 38), sqrt(½ T⁵/L² ∫|jerk|² dt), with L = path_length()
/// (dimensionless). Minimum-jerk straight line: √360 ≈ 18.974. NaN if the path has no length.
double njs(const HandPath& path);
/// The same with L = chord_length(), the convention of the original planner. NaN if the path
/// ends where it starts.
double njs_chord(const HandPath& path);

/// The paper's NMU rule on a speed profile: find the local minima and maxima (the first and
/// last samples count as extrema, plateaus are skipped); each rise from a minimum to the next
/// maximum larger than threshold × max(speed) is one movement unit. threshold: fraction of
/// the peak speed, in [0, 1]; throws std::invalid_argument otherwise.
int count_movement_units(const Eigen::VectorXd& speed, double threshold = 0.10);
/// Number of Movement Units of the hand speed, count_movement_units(path.speed(), threshold).
int nmu(const HandPath& path, double threshold = 0.10);

/// Log dimensionless jerk, −ln(T³/v_peak² ∫|d²v/dt²|² dt), v the velocity vector and v_peak
/// the largest sampled speed (dimensionless). Minimum jerk: −ln(204.8) ≈ −5.322. NaN if the
/// hand never moves.
double ldlj(const HandPath& path);

/// Settings of SPARC (Balasubramanian et al. 2015); the defaults are the authors'.
struct SparcOptions {
  double cutoff_hz = 10.0;            ///< largest frequency considered (Hz)
  double amplitude_threshold = 0.05;  ///< of the normalised magnitude spectrum
  int pad_level = 4;                  ///< FFT length 2^(ceil(log2 N) + pad_level)
};
/// Spectral arc length of a uniformly sampled speed profile (dimensionless, ≤ 0): magnitude
/// spectrum of the zero-padded profile normalised by its peak, kept up to cutoff_hz and then
/// up to the last frequency with magnitude ≥ amplitude_threshold (the adaptive cut-off ω_c),
/// arc length −Σ sqrt((Δf/ω_c)² + ΔM²). NaN if the speed is zero everywhere.
/// Throws std::invalid_argument if sample_rate_hz ≤ 0, speed has < 2 samples or options are
/// out of range.
double sparc_of_speed(const Eigen::VectorXd& speed, double sample_rate_hz,
                      const SparcOptions& options = {});
/// SPARC of the hand speed. A non-uniformly sampled path is first resampled linearly on a
/// uniform grid with the same number of samples and the same span.
double sparc(const HandPath& path, const SparcOptions& options = {});

/// Hand torsion (paper eq. 39), (ṙ · (r̈ × r⃛)) / ‖ṙ × r̈‖², at each sample (1/m). NaN where
/// it is undefined: ṙ and r̈ parallel within 1e-6 rad (straight motion), or |ṙ| or |r̈| below
/// 1e-6 of its largest value on the path (rest, inflections). It is numerically unstable near
/// such samples, e.g. at the ends of a movement.
Eigen::VectorXd hand_torsion(const HandPath& path);

/// Transport and lift/descend components (paper eqs. 40–41) with respect to the straight line
/// from the first to the last sample, all sampled at path.t().
struct PathComponents {
  Eigen::Vector3d direction;       ///< unit start→goal direction u
  Eigen::VectorXd transport;       ///< x(t) = (p − p_start)·u (m)
  Eigen::VectorXd lift;            ///< l(t) = |(p − p_start) − x u| (m)
  Eigen::VectorXd transport_rate;  ///< ẋ = v·u (m/s)
  Eigen::VectorXd lift_rate;       ///< l̇ = w·ẇ/|w|, w the orthogonal part; 0 where w = 0 (m/s)
  Eigen::VectorXd tangential_speed;  ///< sqrt(l̇² + ẋ²) (m/s), eq. 41
};
/// Throws std::invalid_argument if the path ends where it starts (no direction).
PathComponents transport_lift_components(const HandPath& path);

/// Largest sampled speed (m/s) and the first sample time where it occurs (s).
struct SpeedPeak {
  double speed = 0.0;
  double time = 0.0;
};
SpeedPeak peak_speed(const HandPath& path);

/// Settings of measure().
struct MeasureOptions {
  double nmu_threshold = 0.10;  ///< the paper's 10 % rule
  SparcOptions sparc;
};

/// Every scalar measure of a path.
struct Measures {
  double njs = 0.0;              ///< L = path length (dimensionless)
  double njs_chord = 0.0;        ///< L = start–goal distance (dimensionless)
  int nmu = 0;                   ///< with MeasureOptions::nmu_threshold
  double ldlj = 0.0;             ///< dimensionless
  double sparc = 0.0;            ///< dimensionless
  double duration = 0.0;         ///< s
  double path_length = 0.0;      ///< m
  double chord_length = 0.0;     ///< m
  double peak_speed = 0.0;       ///< m/s
  double peak_speed_time = 0.0;  ///< s, on the path's time axis (a sample time)
};
Measures measure(const HandPath& path, const MeasureOptions& options = {});

}  // namespace hump
