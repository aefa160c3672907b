// Figures for people in the CLI's summaries: rounded to what a reader compares. Files (JSON,
// CSV) keep full precision; only the text on the terminal is rounded.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace hump::cli {

inline std::string printed(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

/// A wall-clock time in ms: 3 significant digits below 100 ms ("6.69 ms", "23.4 ms"), whole
/// ms above ("1234 ms").
inline std::string ms_text(double ms) {
  if (!std::isfinite(ms)) return "n/a ms";
  return printed(std::abs(ms) >= 100.0 ? "%.0f ms" : "%.3g ms", ms);
}

/// A movement's time in s, to 0.01 s ("12.11 s").
inline std::string seconds_text(double s) {
  if (!std::isfinite(s)) return "n/a s";
  return printed("%.2f s", s);
}

/// A dimensionless measure (NJS, LDLJ, SPARC): 3 significant digits, whole numbers from 1000
/// on ("49.3", "838", "12345", "-2.29").
inline std::string measure_text(double x) {
  if (!std::isfinite(x)) return "n/a";
  return printed(std::abs(x) >= 1000.0 ? "%.0f" : "%.3g", x);
}

}  // namespace hump::cli
