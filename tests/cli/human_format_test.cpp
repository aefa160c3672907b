// The terminal's rounding (apps/hump/human_format.hpp): significant digits, also where rounding
// carries into the next power of ten (a solve of 0.99966 ms printed "1.000 ms", four digits).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "../support/property_env.hpp"
#include "human_format.hpp"

namespace hump::cli {
namespace {

int significant_digits(const std::string& text) {
  const std::size_t first = text.find_first_not_of("-0.");
  if (first == std::string::npos) return 0;
  int n = 0;
  for (std::size_t i = first; i < text.size(); ++i) n += std::isdigit(static_cast<unsigned char>(text[i])) ? 1 : 0;
  return n;
}

TEST(HumanFormat, SignificantDigitsAlsoWhereRoundingCarries) {
  EXPECT_EQ(significant(0.99966, 3), "1.00");
  EXPECT_EQ(significant(9.996, 3), "10.0");
  EXPECT_EQ(significant(99.96, 3), "100");
  EXPECT_EQ(significant(0.472, 3), "0.472");
  EXPECT_EQ(significant(19.04, 3), "19.0");
  EXPECT_EQ(significant(838.4, 3), "838");
  EXPECT_EQ(ms_text(0.99966), "1.00 ms");
  std::mt19937 rng(test::property_seed());
  std::uniform_real_distribution<double> exponent(-3.0, 2.0), mantissa(1.0, 10.0);
  for (int c = 0; c < test::property_cases(20000); ++c) {
    const double x = mantissa(rng) * std::pow(10.0, std::floor(exponent(rng)));
    const std::string text = significant(x, 3);
    ASSERT_NEAR(std::stod(text), x, 0.5 * std::pow(10.0, std::floor(std::log10(x)) - 2) * 10.0 + 1e-12) << x;
    if (text.find('.') != std::string::npos) ASSERT_EQ(significant_digits(text), 3) << x << " -> " << text;
  }
}

}  // namespace
}  // namespace hump::cli
