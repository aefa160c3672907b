// The SVG plot writer: ticks, tick text, layout (no overlapping text, everything on the
// canvas), escaping, and a seeded property over random plots (HUMP_PROPERTY_CASES/SEED).
#include "hump/report/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>

#include "../support/property_env.hpp"

namespace hump {
namespace {

// Every pair of text boxes is disjoint and every box lies on the canvas.
void expect_readable(const Plot& plot, const std::string& what) {
  const PlotLayout L = layout_plot(plot);
  for (std::size_t i = 0; i < L.texts.size(); ++i) {
    const TextBox& a = L.texts[i];
    EXPECT_GE(a.x, 0.0) << what << ": " << a.role << " \"" << a.text << "\"";
    EXPECT_GE(a.y, 0.0) << what << ": " << a.role << " \"" << a.text << "\"";
    EXPECT_LE(a.x + a.w, L.width + 1e-9) << what << ": " << a.role << " \"" << a.text << "\"";
    EXPECT_LE(a.y + a.h, L.height + 1e-9) << what << ": " << a.role << " \"" << a.text << "\"";
    for (std::size_t j = i + 1; j < L.texts.size(); ++j)
      EXPECT_FALSE(boxes_overlap(a, L.texts[j]))
          << what << ": " << a.role << " \"" << a.text << "\" [" << a.x << ", " << a.y << ", "
          << a.w << " × " << a.h << "] overlaps " << L.texts[j].role << " \"" << L.texts[j].text
          << "\" [" << L.texts[j].x << ", " << L.texts[j].y << ", " << L.texts[j].w << " × "
          << L.texts[j].h << "]";
  }
  EXPECT_GE(L.x_ticks.size(), 2u) << what;
  EXPECT_GE(L.y_ticks.size(), 2u) << what;
  // Ticks lie inside the data range shown.
  for (double v : L.x_ticks) EXPECT_TRUE(v >= L.x_min - 1e-9 && v <= L.x_max + 1e-9) << what;
  for (double v : L.y_ticks) EXPECT_TRUE(v >= L.y_min - 1e-9 && v <= L.y_max + 1e-9) << what;
}

Plot sine_plot() {
  Plot p;
  p.title = "Hand speed, pick";
  p.x_label = "time (s)";
  p.y_label = "hand speed (m/s)";
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(2001, 0.0, 12.5);
  p.series.push_back({"speed |v|", t, (t.array() * 0.5).sin().abs() * 0.12, "#000000", false});
  p.spans = {{0.0, 7.0, "transport", 0, true},
             {7.0, 10.0, "approach", 0, true},
             {10.0, 12.5, "retreat", 0, true}};
  p.markers = {{10.0}};
  p.marker_label = "arm at rest";
  return p;
}

TEST(NiceTicks, StepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(nice_ticks(0.0, 10.0, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(0.0, 1.0, 5), (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  const std::vector<double> t = nice_ticks(-0.037, 0.151, 6);
  ASSERT_GE(t.size(), 2u);
  const double step = t[1] - t[0];
  EXPECT_NEAR(step, 0.05, 1e-15);
  EXPECT_GE(t.front(), -0.037);
  EXPECT_LE(t.back(), 0.151);
  EXPECT_EQ(nice_ticks(3.0, 3.0, 5), std::vector<double>{3.0});
  EXPECT_THROW(nice_ticks(0.0, NAN, 5), std::invalid_argument);
  EXPECT_THROW(nice_ticks(0.0, 1.0, 1), std::invalid_argument);
}

TEST(FormatTick, UsesTheDecimalsOfTheStep) {
  EXPECT_EQ(format_tick(2.0, 2.0), "2");
  EXPECT_EQ(format_tick(0.25, 0.25), "0.25");
  EXPECT_EQ(format_tick(0.5, 0.25), "0.50");
  EXPECT_EQ(format_tick(-0.04, 0.02), "-0.04");
  EXPECT_EQ(format_tick(-1e-17, 0.02), "0.00");  // no "-0.00"
  EXPECT_EQ(format_tick(1500, 500), "1500");
}

TEST(TextWidth, CountsCharactersNotBytes) {
  EXPECT_DOUBLE_EQ(text_width("abc", 10.0), 18.0);
  EXPECT_DOUBLE_EQ(text_width("pick → place", 10.0), 12 * 6.0);  // "→" is 3 bytes, one glyph
}

TEST(Layout, TypicalPlotIsReadable) { expect_readable(sine_plot(), "sine"); }

TEST(Layout, SpanLabelsThatDoNotFitMoveUpOrAreDropped) {
  Plot p = sine_plot();
  p.spans.clear();
  for (int i = 0; i < 40; ++i)  // 40 narrow spans with long labels
    p.spans.push_back({i * 0.3125, (i + 1) * 0.3125, "approach" + std::to_string(i), 0, true});
  const PlotLayout L = layout_plot(p);
  int shown = 0;
  for (const TextBox& b : L.texts) shown += b.role == "span";
  EXPECT_EQ(shown + L.dropped_span_labels, 40);
  EXPECT_GT(L.dropped_span_labels, 0);
  expect_readable(p, "narrow spans");
}

TEST(Layout, LongLegendWrapsWithinTheCanvas) {
  Plot p = sine_plot();
  for (int i = 0; i < 8; ++i)
    p.series.push_back({"a rather long legend entry number " + std::to_string(i), p.series[0].x,
                        p.series[0].y * (1.0 + i), "#123456", i % 2 == 1});
  expect_readable(p, "long legend");
}

TEST(Layout, MismatchedSeriesAndTinyCanvasAreRejected) {
  Plot p = sine_plot();
  p.series[0].y.conservativeResize(10);
  EXPECT_THROW(layout_plot(p), std::invalid_argument);
  Plot q = sine_plot();
  q.width = 50;
  EXPECT_THROW(layout_plot(q), std::invalid_argument);
}

TEST(RenderSvg, IsAStandaloneDocumentWithEscapedText) {
  Plot p = sine_plot();
  p.title = "a < b & \"c\"";
  const std::string svg = render_svg(p);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a < b"), std::string::npos);
  // Nothing to fetch: no href or src other than the clip path's local reference.
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(svg.find("src="), std::string::npos);
  // Every element opened is closed: count <text …>…</text>.
  const std::regex open("<text "), close("</text>");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), open), std::sregex_iterator()),
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), close), std::sregex_iterator()));
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(RenderSvg, LongSeriesAreReducedButKeepTheirPeaks) {
  Plot p = sine_plot();
  const Eigen::Index n = 200000;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, 10.0);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  y[123457] = 1.0;  // a one-sample spike
  p.series = {{"spike", t, y, "#ff0000", false}};
  p.y_range = std::make_pair(-0.1, 1.1);
  const PlotLayout L = layout_plot(p);
  const std::string svg = render_svg(p);
  EXPECT_LT(svg.size(), 200000u) << "about 4 points per pixel column, not 200000";
  char peak[32];
  std::snprintf(peak, sizeof peak, ",%.2f", L.to_px_y(1.0));
  EXPECT_NE(svg.find(peak), std::string::npos) << "the spike's peak is drawn";
}

TEST(RenderSvg, NaNLeavesAGap) {
  Plot p = sine_plot();
  p.series[0].y[1000] = NAN;
  const std::string svg = render_svg(p);
  const std::regex poly("<polyline");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), poly), std::sregex_iterator()), 2);
}

// Property: random plots — data over many orders of magnitude, random spans, labels,
// legends and canvas sizes — lay out without overlapping text.
TEST(LayoutProperty, RandomPlotsAreReadable) {
  std::mt19937 rng(test::property_seed());
  const int cases = test::property_cases(300);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto word = [&](int max_len) {
    std::string s;
    const int n = 1 + static_cast<int>(u(rng) * max_len);
    for (int i = 0; i < n; ++i) s += static_cast<char>('a' + static_cast<int>(u(rng) * 26));
    return s;
  };
  for (int c = 0; c < cases; ++c) {
    Plot p;
    p.width = 400 + 800 * u(rng);
    p.height = 200 + 300 * u(rng);
    p.title = word(40);
    p.x_label = word(30) + " (s)";
    p.y_label = word(30) + " (m)";
    const double x0 = -50 + 100 * u(rng), xs = std::pow(10.0, -2 + 5 * u(rng));
    const double ys = std::pow(10.0, -4 + 8 * u(rng)), yo = (u(rng) - 0.5) * 4 * ys;
    const int n_series = 1 + static_cast<int>(u(rng) * 5);
    for (int s = 0; s < n_series; ++s) {
      Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(300, x0, x0 + xs);
      Eigen::VectorXd y(300);
      for (int i = 0; i < 300; ++i) y[i] = yo + ys * std::sin(0.05 * i * (s + 1) + u(rng));
      p.series.push_back({word(25), x, y, "#000000", false});
    }
    const int n_spans = static_cast<int>(u(rng) * 15);
    double at = x0;
    for (int s = 0; s < n_spans; ++s) {
      const double w = xs * u(rng) / 5;
      p.spans.push_back({at, at + w, word(12), static_cast<int>(u(rng) * 2), u(rng) < 0.7});
      at += w;
    }
    if (u(rng) < 0.5) {
      p.markers.push_back({x0 + xs * u(rng)});
      p.marker_label = word(15);
    }
    if (u(rng) < 0.2) p.y_range = std::make_pair(yo - ys, yo + 0.5 * ys);
    expect_readable(p, "case " + std::to_string(c));
    if (HasFailure()) return;  // one failing case is enough to read
  }
}

}  // namespace
}  // namespace hump
