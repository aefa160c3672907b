// Tests that run IPOPT or compare with it. In a build without it (HUMP_WITH_IPOPT=OFF)
// solve_ipopt throws; these tests are skipped there, saying why, instead of failing.
#pragma once

#include <gtest/gtest.h>

#include "hump/solve/backends.hpp"

// First statement of such a test body.
#define HUMP_SKIP_WITHOUT_IPOPT()  \
  if (!::hump::ipopt_available()) \
  GTEST_SKIP() << "needs IPOPT, and this build has none (HUMP_WITH_IPOPT=OFF)"
