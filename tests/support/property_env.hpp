// Case count and seed of the seeded property tests, from the environment so that the same
// binary runs a quick default (ctest label `property`) and a long run (label `slow`):
// HUMP_PROPERTY_CASES (number of random cases per property), HUMP_PROPERTY_SEED.
#pragma once

#include <cstdlib>

namespace hump::test {

inline long property_env(const char* name, long fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(v, &end, 10);
  return (end != nullptr && *end == '\0' && value > 0) ? value : fallback;
}

inline int property_cases(int fallback) {
  return static_cast<int>(property_env("HUMP_PROPERTY_CASES", fallback));
}
inline unsigned property_seed(unsigned fallback = 20240611u) {
  return static_cast<unsigned>(property_env("HUMP_PROPERTY_SEED", fallback));
}

}  // namespace hump::test
