#include "hump/metrics/measures.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace hump {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// NJS for a given length L; NaN when L = 0 makes it undefined.
double njs_with_length(const HandPath& path, double length) {
  if (!(length > 0.0)) return kNaN;
  const double T = path.duration();
  return std::sqrt(0.5 * std::pow(T, 5) / (length * length) * squared_jerk_integral(path));
}

// Speed resampled on a uniform grid of the same size and span (linear interpolation).
Eigen::VectorXd uniform_speed(const HandPath& path) {
  const Eigen::VectorXd speed = path.speed();
  if (path.uniformly_sampled()) return speed;
  const Eigen::VectorXd& t = path.t();
  const Eigen::Index n = t.size();
  const double step = path.duration() / static_cast<double>(n - 1);
  Eigen::VectorXd out(n);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ti = i + 1 == n ? t(n - 1) : t(0) + static_cast<double>(i) * step;
    while (k + 2 < n && t(k + 1) < ti) ++k;
    const double s = (ti - t(k)) / (t(k + 1) - t(k));
    out(i) = (1.0 - s) * speed(k) + s * speed(k + 1);
  }
  return out;
}

}  // namespace

double path_length(const HandPath& path) {
  const Eigen::Matrix3Xd& p = path.position();
  double sum = 0.0;
  for (Eigen::Index i = 1; i < p.cols(); ++i) sum += (p.col(i) - p.col(i - 1)).norm();
  return sum;
}

double chord_length(const HandPath& path) {
  const Eigen::Matrix3Xd& p = path.position();
  return (p.col(p.cols() - 1) - p.col(0)).norm();
}

double squared_jerk_integral(const HandPath& path) {
  return trapezoid(path.t(), path.jerk().colwise().squaredNorm().transpose());
}

double njs(const HandPath& path) { return njs_with_length(path, path_length(path)); }

double njs_chord(const HandPath& path) { return njs_with_length(path, chord_length(path)); }

int count_movement_units(const Eigen::VectorXd& speed, double threshold) {
  if (!(threshold >= 0.0 && threshold <= 1.0))
    throw std::invalid_argument("NMU threshold " + std::to_string(threshold) +
                                " is outside [0, 1], expected a fraction of the peak speed");
  if (speed.size() < 2) return 0;
  const double rise_needed = threshold * speed.maxCoeff();
  // Walk the profile; a change of direction marks an extremum at the previous sample.
  int units = 0;
  int direction = 0;  // +1 rising, −1 falling, 0 not yet known
  double last_extremum = speed(0);
  auto close_rise = [&](double maximum) {
    if (maximum - last_extremum > rise_needed) ++units;
  };
  for (Eigen::Index i = 1; i < speed.size(); ++i) {
    const double step = speed(i) - speed(i - 1);
    if (step == 0.0) continue;  // plateau: the extremum is still open
    const int new_direction = step > 0.0 ? 1 : -1;
    if (direction != 0 && new_direction != direction) {
      if (direction > 0) close_rise(speed(i - 1));
      last_extremum = speed(i - 1);
    }
    direction = new_direction;
  }
  if (direction > 0) close_rise(speed(speed.size() - 1));
  return units;
}

int nmu(const HandPath& path, double threshold) {
  return count_movement_units(path.speed(), threshold);
}

double ldlj(const HandPath& path) {
  const double v_peak = peak_speed(path).speed;
  if (!(v_peak > 0.0)) return kNaN;
  const double T = path.duration();
  // d²v/dt² of the velocity vector is the jerk.
  return -std::log(std::pow(T, 3) / (v_peak * v_peak) * squared_jerk_integral(path));
}

double sparc_of_speed(const Eigen::VectorXd& speed, double sample_rate_hz,
                      const SparcOptions& options) {
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz))
    throw std::invalid_argument("SPARC: sample rate " + std::to_string(sample_rate_hz) +
                                " Hz, expected a positive finite rate");
  if (speed.size() < 2)
    throw std::invalid_argument("SPARC: " + std::to_string(speed.size()) +
                                " speed samples, expected at least 2");
  if (!(options.cutoff_hz > 0.0) || !(options.amplitude_threshold >= 0.0) ||
      options.pad_level < 0 || options.pad_level > 8)
    throw std::invalid_argument(
        "SPARC: options out of range, expected cutoff_hz > 0, amplitude_threshold >= 0, "
        "pad_level in [0, 8]");

  // Zero-padded FFT length 2^(ceil(log2 N) + pad_level).
  int bits = 0;
  while ((Eigen::Index{1} << bits) < speed.size()) ++bits;
  const Eigen::Index nfft = Eigen::Index{1} << (bits + options.pad_level);
  std::vector<double> padded(static_cast<std::size_t>(nfft), 0.0);
  for (Eigen::Index i = 0; i < speed.size(); ++i) padded[static_cast<std::size_t>(i)] = speed(i);
  // The spectrum of a real profile is conjugate-symmetric: its first nfft/2 + 1 bins hold
  // every magnitude (the peak too), and they cover the cut-off unless it lies above the
  // Nyquist frequency. One FFT object per thread keeps its plans (the twiddle factors of a
  // 2^17-point transform cost as much as the transform itself).
  thread_local Eigen::FFT<double> fft;
  const bool half = options.cutoff_hz < 0.5 * sample_rate_hz;
  if (half)
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  else
    fft.ClearFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);

  double peak = 0.0;
  for (const auto& c : spectrum) peak = std::max(peak, std::abs(c));
  if (!(peak > 0.0)) return kNaN;

  // Bins 0..last_bin lie at or below the fixed cut-off.
  const double df = sample_rate_hz / static_cast<double>(nfft);
  const auto last_bin = std::min<Eigen::Index>(
      static_cast<Eigen::Index>(spectrum.size()) - 1,
      static_cast<Eigen::Index>(std::floor(options.cutoff_hz / df)));
  Eigen::VectorXd magnitude(last_bin + 1);
  for (Eigen::Index k = 0; k <= last_bin; ++k)
    magnitude(k) = std::abs(spectrum[static_cast<std::size_t>(k)]) / peak;

  // Adaptive cut-off: keep the band from the first to the last bin above the threshold.
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index k = 0; k <= last_bin; ++k) {
    if (magnitude(k) >= options.amplitude_threshold) {
      if (first < 0) first = k;
      last = k;
    }
  }
  if (first < 0 || last == first) return 0.0;  // no band: no arc

  // Frequencies normalised by the band width (ω_c in the paper's definition).
  const double inv_bins = 1.0 / static_cast<double>(last - first);
  double arc = 0.0;
  for (Eigen::Index k = first + 1; k <= last; ++k) {
    const double dm = magnitude(k) - magnitude(k - 1);
    arc += std::sqrt(inv_bins * inv_bins + dm * dm);
  }
  return -arc;
}

double sparc(const HandPath& path, const SparcOptions& options) {
  const double rate = static_cast<double>(path.size() - 1) / path.duration();
  return sparc_of_speed(uniform_speed(path), rate, options);
}

Eigen::VectorXd hand_torsion(const HandPath& path) {
  // Below these fractions (of the angle in rad, of the largest speed / acceleration) the
  // frame is degenerate and round-off alone would set the value.
  constexpr double kMinSine = 1e-6;
  constexpr double kMinFraction = 1e-6;
  const Eigen::Matrix3Xd& vel = path.velocity();
  const Eigen::Matrix3Xd& acc = path.acceleration();
  const double min_speed = kMinFraction * vel.colwise().norm().maxCoeff();
  const double min_acceleration = kMinFraction * acc.colwise().norm().maxCoeff();
  Eigen::VectorXd torsion(path.size());
  for (Eigen::Index i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d v = vel.col(i);
    const Eigen::Vector3d a = acc.col(i);
    const Eigen::Vector3d cross = v.cross(a);
    const double cross_norm = cross.norm();
    const bool defined = v.norm() > min_speed && a.norm() > min_acceleration &&
                         cross_norm > kMinSine * v.norm() * a.norm();
    torsion(i) = defined ? cross.dot(path.jerk().col(i)) / (cross_norm * cross_norm) : kNaN;
  }
  return torsion;
}

PathComponents transport_lift_components(const HandPath& path) {
  const Eigen::Matrix3Xd& p = path.position();
  const Eigen::Matrix3Xd& v = path.velocity();
  const Eigen::Index n = path.size();
  const Eigen::Vector3d start = p.col(0);
  const Eigen::Vector3d chord = p.col(n - 1) - start;
  if (!(chord.norm() > 0.0))
    throw std::invalid_argument(
        "transport/lift components: the path ends where it starts, expected distinct start "
        "and goal positions");
  PathComponents c;
  c.direction = chord.normalized();
  c.transport.resize(n);
  c.lift.resize(n);
  c.transport_rate.resize(n);
  c.lift_rate.resize(n);
  c.tangential_speed.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d d = p.col(i) - start;
    const double x = d.dot(c.direction);
    const Eigen::Vector3d w = d - x * c.direction;  // orthogonal part
    const double x_rate = v.col(i).dot(c.direction);
    const Eigen::Vector3d w_rate = v.col(i) - x_rate * c.direction;
    const double l = w.norm();
    // |w| is not differentiable where w = 0; there the movement is on the line.
    const double l_rate = l > 0.0 ? w.dot(w_rate) / l : 0.0;
    c.transport(i) = x;
    c.lift(i) = l;
    c.transport_rate(i) = x_rate;
    c.lift_rate(i) = l_rate;
    c.tangential_speed(i) = std::hypot(l_rate, x_rate);
  }
  return c;
}

SpeedPeak peak_speed(const HandPath& path) {
  const Eigen::VectorXd speed = path.speed();
  Eigen::Index at = 0;
  const double peak = speed.maxCoeff(&at);
  return {peak, path.t()(at)};
}

Measures measure(const HandPath& path, const MeasureOptions& options) {
  Measures m;
  m.duration = path.duration();
  m.path_length = path_length(path);
  m.chord_length = chord_length(path);
  m.njs = njs_with_length(path, m.path_length);
  m.njs_chord = njs_with_length(path, m.chord_length);
  m.nmu = nmu(path, options.nmu_threshold);
  m.ldlj = ldlj(path);
  m.sparc = sparc(path, options.sparc);
  const SpeedPeak peak = peak_speed(path);
  m.peak_speed = peak.speed;
  m.peak_speed_time = peak.time;
  return m;
}

}  // namespace hump
