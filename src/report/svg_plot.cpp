#include "hump/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hump {

namespace {

constexpr double kLineHeight = 1.25;  // text box height per font px
constexpr double kPad = 6.0;          // px between neighbouring pieces
constexpr int kMaxSpanLevels = 4;     // label strips above the plot area
constexpr double kSwatch = 20.0;      // legend line length (px)
// x tick labels start this far below the axis: more than half a label's height, so that they
// clear a y tick label centred on the bottom edge.
constexpr double kXTickGap = 0.5 * 1.25 * kPlotFontPx + 2.0;

double text_height(double font_px) { return kLineHeight * font_px; }

// Coordinates in the SVG: two decimals are well below a pixel.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
  return buf;
}

struct Range {
  double lo = 0.0, hi = 1.0;
};

Range data_x_range(const Plot& plot) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotSeries& s : plot.series)
    for (Eigen::Index i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i])) lo = std::min(lo, s.x[i]), hi = std::max(hi, s.x[i]);
  for (const PlotSpan& s : plot.spans) lo = std::min(lo, s.x0), hi = std::max(hi, s.x1);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi <= lo) return {lo - 0.5, lo + 0.5};
  return {lo, hi};
}

Range data_y_range(const Plot& plot) {
  if (plot.y_range) return {plot.y_range->first, plot.y_range->second};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotSeries& s : plot.series)
    for (Eigen::Index i = 0; i < s.y.size(); ++i)
      if (std::isfinite(s.y[i])) lo = std::min(lo, s.y[i]), hi = std::max(hi, s.y[i]);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
    const double d = std::max(1e-3, 0.1 * std::abs(lo));
    return {lo - d, hi + d};
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

// `text` cut to fit `max_w` px, ending in "…" when cut.
std::string fit_text(const std::string& text, double font_px, double max_w) {
  if (text_width(text, font_px) <= max_w) return text;
  std::string s = text;
  while (!s.empty() && text_width(s + "…", font_px) > max_w) {
    s.pop_back();
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
    if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0x80)) s.pop_back();  // lead byte
  }
  return s + "…";
}

// Legend entries: one per distinct series label, then the markers'.
struct LegendItem {
  std::string text;
  int series = -1;  // -1: the marker entry
};

std::vector<LegendItem> legend_items(const Plot& plot) {
  std::vector<LegendItem> items;
  for (int i = 0; i < static_cast<int>(plot.series.size()); ++i) {
    const std::string& l = plot.series[i].label;
    if (l.empty()) continue;
    if (std::none_of(items.begin(), items.end(),
                     [&](const LegendItem& it) { return it.text == l; }))
      items.push_back({l, i});
  }
  if (!plot.marker_label.empty() && !plot.markers.empty()) items.push_back({plot.marker_label, -1});
  return items;
}

// Places the span labels in levels (x only): each label takes the lowest free level at or
// above its row where it overlaps no placed label and stays inside [left, right].
struct SpanLabel {
  int span = 0;
  int level = 0;
  double x = 0.0, w = 0.0;
};

std::vector<SpanLabel> place_span_labels(const Plot& plot, const PlotLayout& L, int& dropped) {
  std::vector<SpanLabel> placed;
  dropped = 0;
  for (int i = 0; i < static_cast<int>(plot.spans.size()); ++i) {
    const PlotSpan& s = plot.spans[i];
    if (s.label.empty()) continue;
    const double w = text_width(s.label, kPlotFontPx);
    const double c = 0.5 * (L.to_px_x(s.x0) + L.to_px_x(s.x1));
    double x = std::clamp(c - 0.5 * w, L.left, L.right - w);
    if (w > L.right - L.left) {
      ++dropped;
      continue;
    }
    bool done = false;
    for (int level = std::max(0, s.row); level < kMaxSpanLevels && !done; ++level) {
      const bool clash = std::any_of(placed.begin(), placed.end(), [&](const SpanLabel& p) {
        return p.level == level && x < p.x + p.w + 4.0 && p.x < x + w + 4.0;
      });
      if (!clash) {
        placed.push_back({i, level, x, w});
        done = true;
      }
    }
    if (!done) ++dropped;
  }
  return placed;
}

// Ticks for an axis of `length_px` whose labels need `label_px` each along the axis.
std::vector<double> fitting_ticks(double lo, double hi, double length_px,
                                  const std::function<double(double, double)>& label_px) {
  for (int n = 10; n >= 2; --n) {
    std::vector<double> t = nice_ticks(lo, hi, n);
    if (t.size() < 2) return t;
    const double step = t[1] - t[0];
    const double px_per_step = step / (hi - lo) * length_px;
    double widest = 0.0;
    for (double v : t) widest = std::max(widest, label_px(v, step));
    if (widest + 2.0 * kPad <= px_per_step) return t;
  }
  return nice_ticks(lo, hi, 2);
}

}  // namespace

double PlotLayout::to_px_x(double x) const {
  return left + (x - x_min) / (x_max - x_min) * (right - left);
}
double PlotLayout::to_px_y(double y) const {
  return bottom - (y - y_min) / (y_max - y_min) * (bottom - top);
}

double text_width(const std::string& text, double font_px) {
  std::size_t chars = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++chars;  // count code points, not UTF-8 continuation bytes
  return 0.6 * font_px * static_cast<double>(chars);
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument("nice_ticks: bounds must be finite");
  if (max_ticks < 2) throw std::invalid_argument("nice_ticks: max_ticks must be at least 2");
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) return {lo};
  const double raw = (hi - lo) / (max_ticks - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1.0 - 1e-12)) {
      step = m * mag;
      break;
    }
  std::vector<double> out;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int k = 0;; ++k) {
    double v = first + k * step;
    if (v > hi + 1e-9 * step) break;
    if (std::abs(v) < 1e-9 * step) v = 0.0;
    out.push_back(v);
  }
  return out;
}

std::string format_tick(double value, double step) {
  int decimals = 0;
  step = std::abs(step);
  if (step > 0.0 && std::isfinite(step))
    while (decimals < 8) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
      ++decimals;
    }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) s = decimals ? s.substr(s[0] == '-') : "0";
  return s;
}

bool boxes_overlap(const TextBox& a, const TextBox& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

PlotLayout layout_plot(const Plot& plot) {
  if (!(plot.width > 100.0) || !(plot.height > 100.0))
    throw std::invalid_argument("layout_plot: the canvas must be larger than 100 × 100 px");
  for (const PlotSeries& s : plot.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("layout_plot: series \"" + s.label + "\" has " +
                                  std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
  PlotLayout L;
  L.width = plot.width;
  const Range xr = data_x_range(plot), yr = data_y_range(plot);
  L.x_min = xr.lo, L.x_max = xr.hi, L.y_min = yr.lo, L.y_max = yr.hi;
  const double fh = text_height(kPlotFontPx);
  const double th = text_height(kPlotTitleFontPx);
  const std::vector<LegendItem> legend = legend_items(plot);
  const double ylabel_w = text_width(plot.y_label, kPlotFontPx);

  // The left margin depends on the y tick labels, which depend on the plot height, which
  // depends on the rows above the plot, which depend on the left margin: settle in a few passes.
  std::vector<double> y_ticks = nice_ticks(yr.lo, yr.hi, 6);
  // The first and last x tick labels are centred on the plot's edges: keep room for half of
  // the widest label any tick choice could print.
  double x_label_max = 0.0;
  for (int n = 2; n <= 10; ++n) {
    const std::vector<double> t = nice_ticks(xr.lo, xr.hi, n);
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    for (double v : t)
      x_label_max = std::max(x_label_max, text_width(format_tick(v, step), kPlotFontPx));
  }
  std::vector<SpanLabel> span_labels;
  std::vector<TextBox> legend_boxes;
  double legend_bottom = 0.0;
  auto widest_y = [](const std::vector<double>& t) {
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    double w = 0.0;
    for (double v : t) w = std::max(w, text_width(format_tick(v, step), kPlotFontPx));
    return w;
  };
  // The margin only grows from pass to pass, so this settles; it stops when the ticks that
  // fit the plot's height need no more room than the margin gives.
  double widest = 0.0;
  for (int pass = 0; pass < 8; ++pass) {
    widest = std::max(widest, widest_y(y_ticks));
    L.left = std::max(8.0 + fh + kPad + widest + kPad, 4.0 + 0.5 * x_label_max);
    L.right = plot.width - std::max(16.0, 4.0 + 0.5 * x_label_max);
    L.texts.clear();
    double y = 8.0;
    if (!plot.title.empty()) {
      const std::string t = fit_text(plot.title, kPlotTitleFontPx, L.right - L.left);
      L.texts.push_back({t, L.left, y, text_width(t, kPlotTitleFontPx), th, "title"});
      y += th + 4.0;
    }
    // Legend: items flow left to right from the plot's left edge and wrap.
    legend_boxes.clear();
    double x = L.left;
    if (!legend.empty()) {
      for (const LegendItem& it : legend) {
        const std::string t = fit_text(it.text, kPlotFontPx, L.right - L.left - kSwatch - 4.0);
        const double w = text_width(t, kPlotFontPx);
        if (x > L.left && x + kSwatch + 4.0 + w > L.right) {
          x = L.left;
          y += fh + 2.0;
        }
        legend_boxes.push_back({t, x + kSwatch + 4.0, y, w, fh, "legend"});
        x += kSwatch + 4.0 + w + 16.0;
      }
      y += fh + 4.0;
    }
    legend_bottom = y;
    span_labels = place_span_labels(plot, L, L.dropped_span_labels);
    int levels = 0;
    for (const SpanLabel& s : span_labels) levels = std::max(levels, s.level + 1);
    L.top = legend_bottom + levels * (fh + 2.0) + (levels ? 2.0 : 0.0);
    // Below the plot: tick labels and the x label; the canvas grows to keep the plot usable
    // and tall enough for the rotated y label.
    const double below = kXTickGap + fh + kPad + fh + 8.0;
    const double min_plot = std::max(120.0, ylabel_w + 8.0);
    L.height = std::max(plot.height, L.top + min_plot + below);
    L.bottom = L.height - below;
    const double plot_h = L.bottom - L.top;
    y_ticks = fitting_ticks(yr.lo, yr.hi, plot_h, [&](double, double) { return fh; });
    if (widest_y(y_ticks) <= widest) break;
  }

  // Texts: legend, span labels (bottom level nearest the plot), ticks, axis labels.
  for (const TextBox& b : legend_boxes) L.texts.push_back(b);
  for (const SpanLabel& s : span_labels) {
    const double y = L.top - (s.level + 1) * (fh + 2.0);
    L.texts.push_back({plot.spans[s.span].label, s.x, y, s.w, fh, "span"});
  }
  L.y_ticks = y_ticks;
  const double ystep = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  for (double v : y_ticks) {
    const std::string t = format_tick(v, ystep);
    const double w = text_width(t, kPlotFontPx);
    L.texts.push_back({t, L.left - kPad - w, L.to_px_y(v) - 0.5 * fh, w, fh, "ytick"});
  }
  L.x_ticks = fitting_ticks(xr.lo, xr.hi, L.right - L.left, [&](double v, double step) {
    return text_width(format_tick(v, step), kPlotFontPx);
  });
  const double xstep = L.x_ticks.size() > 1 ? L.x_ticks[1] - L.x_ticks[0] : 1.0;
  for (double v : L.x_ticks) {
    const std::string t = format_tick(v, xstep);
    const double w = text_width(t, kPlotFontPx);
    L.texts.push_back({t, L.to_px_x(v) - 0.5 * w, L.bottom + kXTickGap, w, fh, "xtick"});
  }
  if (!plot.x_label.empty()) {
    const std::string t = fit_text(plot.x_label, kPlotFontPx, L.right - L.left);
    const double w = text_width(t, kPlotFontPx);
    L.texts.push_back(
        {t, 0.5 * (L.left + L.right) - 0.5 * w, L.bottom + kXTickGap + fh + kPad, w, fh, "xlabel"});
  }
  if (!plot.y_label.empty())  // rotated by −90°: the box is tall and narrow
    L.texts.push_back(
        {plot.y_label, 8.0, 0.5 * (L.top + L.bottom) - 0.5 * ylabel_w, fh, ylabel_w, "ylabel"});
  return L;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

// Polyline points of one finite run [a, b) of a series, reduced per pixel column.
void append_run(const PlotLayout& L, const PlotSeries& s, Eigen::Index a, Eigen::Index b,
                std::ostringstream& out) {
  std::vector<Eigen::Index> keep;
  Eigen::Index i = a;
  while (i < b) {
    const long col = std::lround(std::floor(L.to_px_x(s.x[i])));
    Eigen::Index j = i, lo = i, hi = i;
    while (j < b && std::lround(std::floor(L.to_px_x(s.x[j]))) == col) {
      if (s.y[j] < s.y[lo]) lo = j;
      if (s.y[j] > s.y[hi]) hi = j;
      ++j;
    }
    for (Eigen::Index k : {i, std::min(lo, hi), std::max(lo, hi), j - 1})
      if (keep.empty() || keep.back() < k) keep.push_back(k);
    i = j;
  }
  if (keep.size() < 2) return;
  out << "<polyline fill=\"none\" stroke=\"" << xml_escape(s.color) << "\" stroke-width=\"1.6\""
      << (s.dashed ? " stroke-dasharray=\"6 3\"" : "") << " points=\"";
  for (Eigen::Index k : keep) out << num(L.to_px_x(s.x[k])) << ',' << num(L.to_px_y(s.y[k])) << ' ';
  out << "\"/>\n";
}

void text_element(std::ostringstream& out, const TextBox& b, double font_px,
                  const std::string& extra = {}) {
  out << "<text x=\"" << num(b.x) << "\" y=\"" << num(b.y + 0.95 * font_px) << "\" font-size=\""
      << font_px << "\"" << extra << ">" << xml_escape(b.text) << "</text>\n";
}

}  // namespace

std::string render_svg(const Plot& plot) {
  const PlotLayout L = layout_plot(plot);
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(L.width) << "\" height=\""
      << num(L.height) << "\" viewBox=\"0 0 " << num(L.width) << ' ' << num(L.height)
      << "\" font-family=\"DejaVu Sans Mono, Liberation Mono, Courier New, monospace\">\n";
  out << "<title>" << xml_escape(plot.title) << "</title>\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out << "<defs><clipPath id=\"area\"><rect x=\"" << num(L.left) << "\" y=\"" << num(L.top)
      << "\" width=\"" << num(L.right - L.left) << "\" height=\"" << num(L.bottom - L.top)
      << "\"/></clipPath></defs>\n";
  // Spans: alternating shades, a thin line at each boundary.
  for (std::size_t i = 0; i < plot.spans.size(); ++i) {
    const PlotSpan& s = plot.spans[i];
    const double x0 = std::max(L.left, L.to_px_x(s.x0)), x1 = std::min(L.right, L.to_px_x(s.x1));
    if (s.shaded && x1 > x0)
      out << "<rect x=\"" << num(x0) << "\" y=\"" << num(L.top) << "\" width=\"" << num(x1 - x0)
          << "\" height=\"" << num(L.bottom - L.top) << "\" fill=\""
          << (i % 2 ? "#eef3f9" : "#f7f7f2") << "\"/>\n";
    out << "<line x1=\"" << num(x0) << "\" y1=\"" << num(L.top) << "\" x2=\"" << num(x0)
        << "\" y2=\"" << num(L.bottom) << "\" stroke=\"#b0b0b0\" stroke-width=\"0.8\"/>\n";
  }
  // Grid and frame.
  for (double v : L.y_ticks)
    out << "<line x1=\"" << num(L.left) << "\" y1=\"" << num(L.to_px_y(v)) << "\" x2=\""
        << num(L.right) << "\" y2=\"" << num(L.to_px_y(v)) << "\" stroke=\""
        << (v == 0.0 ? "#707070" : "#dddddd") << "\" stroke-width=\"0.8\"/>\n";
  for (double v : L.x_ticks)
    out << "<line x1=\"" << num(L.to_px_x(v)) << "\" y1=\"" << num(L.bottom) << "\" x2=\""
        << num(L.to_px_x(v)) << "\" y2=\"" << num(L.bottom + 4.0)
        << "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  for (double v : L.y_ticks)
    out << "<line x1=\"" << num(L.left - 4.0) << "\" y1=\"" << num(L.to_px_y(v)) << "\" x2=\""
        << num(L.left) << "\" y2=\"" << num(L.to_px_y(v))
        << "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  // Curves, clipped to the plot area, split at NaN.
  out << "<g clip-path=\"url(#area)\">\n";
  for (const PlotSeries& s : plot.series) {
    Eigen::Index i = 0;
    const Eigen::Index n = s.x.size();
    while (i < n) {
      while (i < n && !(std::isfinite(s.x[i]) && std::isfinite(s.y[i]))) ++i;
      Eigen::Index j = i;
      while (j < n && std::isfinite(s.x[j]) && std::isfinite(s.y[j])) ++j;
      if (j > i) append_run(L, s, i, j, out);
      i = j;
    }
  }
  out << "</g>\n";
  out << "<rect x=\"" << num(L.left) << "\" y=\"" << num(L.top) << "\" width=\""
      << num(L.right - L.left) << "\" height=\"" << num(L.bottom - L.top)
      << "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  // Markers: small triangles standing on the x axis.
  for (const PlotMarker& m : plot.markers) {
    if (m.x < L.x_min || m.x > L.x_max) continue;
    const double x = L.to_px_x(m.x);
    out << "<path d=\"M" << num(x - 4.5) << ',' << num(L.bottom) << " L" << num(x + 4.5) << ','
        << num(L.bottom) << " L" << num(x) << ',' << num(L.bottom - 8.0)
        << " Z\" fill=\"#c0392b\"/>\n";
  }
  // Text.
  for (const TextBox& b : L.texts) {
    if (b.role == "title") {
      text_element(out, b, kPlotTitleFontPx, " font-weight=\"bold\"");
    } else if (b.role == "ylabel") {
      const double cx = b.x + 0.5 * b.w, cy = b.y + 0.5 * b.h;
      out << "<text x=\"" << num(cx) << "\" y=\"" << num(cy) << "\" font-size=\"" << kPlotFontPx
          << "\" text-anchor=\"middle\" dominant-baseline=\"central\" transform=\"rotate(-90 "
          << num(cx) << ' ' << num(cy) << ")\">" << xml_escape(b.text) << "</text>\n";
    } else {
      text_element(out, b, kPlotFontPx, b.role == "span" ? " fill=\"#444444\"" : "");
    }
  }
  // Legend swatches, left of each legend text.
  const std::vector<LegendItem> legend = legend_items(plot);
  std::size_t li = 0;
  for (const TextBox& b : L.texts) {
    if (b.role != "legend" || li >= legend.size()) continue;
    const LegendItem& it = legend[li++];
    const double y = b.y + 0.5 * b.h, x = b.x - 4.0 - kSwatch;
    if (it.series >= 0) {
      const PlotSeries& s = plot.series[static_cast<std::size_t>(it.series)];
      out << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch)
          << "\" y2=\"" << num(y) << "\" stroke=\"" << xml_escape(s.color)
          << "\" stroke-width=\"2.5\"" << (s.dashed ? " stroke-dasharray=\"6 3\"" : "") << "/>\n";
    } else {
      const double c = x + 0.5 * kSwatch;
      out << "<path d=\"M" << num(c - 4.5) << ',' << num(y + 4.0) << " L" << num(c + 4.5) << ','
          << num(y + 4.0) << " L" << num(c) << ',' << num(y - 4.0) << " Z\" fill=\"#c0392b\"/>\n";
    }
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace hump
