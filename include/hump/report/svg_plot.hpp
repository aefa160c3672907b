// A small, dependency-free line-chart writer for the report's figures: axes with ticks and
// units, a legend, shaded and labelled spans (phases), markers (stops), written as a
// standalone SVG document. The layout is computed first (layout_plot) and every piece of text
// gets a bounding box, so that tests can check that no two labels overlap.
//
// Text is set in a monospace font: its advance width is 0.6 em per character in the fonts a
// browser picks for `monospace` (DejaVu Sans Mono, Liberation Mono, Courier), which makes the
// bounding boxes of the layout a safe estimate of what is drawn.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hump {

/// One curve. NaN values in y leave a gap (e.g. hand torsion where it is undefined).
struct PlotSeries {
  std::string label;     ///< legend text
  Eigen::VectorXd x, y;  ///< same size; x increasing
  std::string color = "#000000";
  bool dashed = false;
};

/// A shaded x interval with a label above the plot area (a phase of a movement). Spans with
/// the same `row` share one label strip; rows are drawn from the plot area upwards.
struct PlotSpan {
  double x0 = 0.0, x1 = 0.0;
  std::string label;
  int row = 0;
  bool shaded = true;
};

/// A marker on the x axis (a small triangle, no text): e.g. an instant where the hand rests.
struct PlotMarker {
  double x = 0.0;
};

struct Plot {
  std::string title;
  std::string x_label;  ///< with the unit, e.g. "time (s)"
  std::string y_label;  ///< with the unit, e.g. "hand speed (m/s)"
  std::vector<PlotSeries> series;
  std::vector<PlotSpan> spans;
  std::vector<PlotMarker> markers;
  std::string marker_label;  ///< legend entry of the markers (empty: none)
  /// Fixed y range; curves outside it are clipped. Empty: the data's range, padded by 5 %.
  std::optional<std::pair<double, double>> y_range;
  double width = 760.0;   ///< px
  double height = 330.0;  ///< px
};

/// The bounding box of one piece of text, in SVG pixels (y down).
struct TextBox {
  std::string text;
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;  ///< top-left corner and size
  std::string role;  ///< "title", "legend", "span", "xtick", "ytick", "xlabel", "ylabel"
};

/// Where everything goes. The plot area is [left, right] × [top, bottom] px.
struct PlotLayout {
  double width = 0.0, height = 0.0;
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;  ///< data range shown
  std::vector<double> x_ticks, y_ticks;
  std::vector<TextBox> texts;
  /// Spans whose label did not fit in any strip row and was left out (their band is drawn).
  int dropped_span_labels = 0;
  double to_px_x(double x) const;
  double to_px_y(double y) const;
};

constexpr double kPlotFontPx = 12.0;       ///< tick labels, legend, span labels
constexpr double kPlotTitleFontPx = 14.0;  ///< title
/// Advance width of `text` in the monospace font at `font_px` (0.6 em per character; UTF-8
/// continuation bytes do not count).
double text_width(const std::string& text, double font_px);

/// Up to about `max_ticks` "nice" tick values (1, 2, 2.5 or 5 × 10^k steps) within [lo, hi].
/// lo == hi gives that one value. Throws std::invalid_argument for non-finite bounds or
/// max_ticks < 2.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);
/// A tick value as text: as few decimals as the step needs ("0", "2.5", "-0.04").
std::string format_tick(double value, double step);

/// The layout of a plot: data range, ticks (as many as fit without overlapping labels),
/// legend rows, span-label strips. Throws std::invalid_argument for a series whose x and y
/// sizes differ or a non-positive canvas.
PlotLayout layout_plot(const Plot& plot);

/// True when the two boxes overlap (touching edges do not count).
bool boxes_overlap(const TextBox& a, const TextBox& b);

/// The plot as a standalone SVG document (UTF-8, no external references). Long series are
/// reduced to the first, lowest, highest and last point per pixel column, which keeps every
/// peak visible.
std::string render_svg(const Plot& plot);

/// `text` with &, <, >, " escaped for XML and HTML.
std::string xml_escape(const std::string& text);

}  // namespace hump
