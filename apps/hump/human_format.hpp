// Figures for people in the CLI's summaries: rounded to what a reader compares. Files (JSON,
// CSV) keep full precision; only the text on the terminal is rounded.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace hump::cli {

inline std::string printed(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

/// `digits` significant digits in fixed notation, trailing zeros kept ("19.0", "2.90",
/// "0.472", "838"); at most 6 decimals.
inline std::string significant(double x, int digits) {
  if (x == 0.0 || !std::isfinite(x)) return printed("%.0f", x);
  int magnitude = static_cast<int>(std::floor(std::log10(std::abs(x))));
  // Rounding may carry into the next power of ten (0.99966 at 3 digits is 1.00, not 1.000).
  const double rounded_up = std::pow(10.0, magnitude + 1) - 0.5 * std::pow(10.0, magnitude + 1 - digits);
  if (std::abs(x) >= rounded_up) ++magnitude;
  const int decimals = std::clamp(digits - 1 - magnitude, 0, 6);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

/// A wall-clock time in ms: 3 significant digits, whole ms from 100 ms on ("6.69 ms",
/// "23.4 ms", "1234 ms").
inline std::string ms_text(double ms) {
  if (!std::isfinite(ms)) return "n/a ms";
  return significant(ms, 3) + " ms";
}

/// A movement's time in s, to 0.01 s ("12.11 s").
inline std::string seconds_text(double s) {
  if (!std::isfinite(s)) return "n/a s";
  return printed("%.2f s", s);
}

/// A dimensionless measure (NJS, LDLJ, SPARC): 3 significant digits, whole numbers from 100
/// on ("19.0", "49.3", "838", "12345", "-2.29").
inline std::string measure_text(double x) {
  if (!std::isfinite(x)) return "n/a";
  return significant(x, 3);
}

}  // namespace hump::cli
