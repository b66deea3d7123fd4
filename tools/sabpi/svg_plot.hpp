// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A small SVG writer for the figures of `sabpi bench plot` (panels of box plots, one box per
/// group, and panels of lines with an optional band) and of `sabpi plan --svg` (the shapes of
/// policy_svg.hpp). No dependency beyond the standard library; the output is a
/// self-contained SVG 1.1 document.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sabpi::cli::svg {

/// `s` with the five XML special characters escaped.
inline std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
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
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A coordinate or a tick label: at most `digits` decimals, trailing zeros dropped.
inline std::string number(double x, int digits = 2) {
  if (!std::isfinite(x)) x = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

/// A qualitative palette (colour-blind friendly, Okabe-Ito); index i wraps around.
inline const char* color(std::size_t i) {
  static constexpr const char* palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                            "#E69F00", "#56B4E9", "#F0E442", "#000000"};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

/// How a shape is painted: SVG's fill, stroke and opacity attributes.
struct Style {
  std::string_view fill = "none";
  std::string_view stroke = "none";
  double stroke_width = 1;
  double opacity = 1;  ///< fill-opacity
  std::string_view dash = {};
};

/// An SVG document built element by element.
class Canvas {
 public:
  Canvas(double width, double height) : width_(width), height_(height) {}

  /// Opens a `<g>`: `id` names it (e.g. for `rsvg-convert --export-id`), `attributes` is
  /// verbatim markup such as `clip-path="url(#c1)"`.
  void begin_group(std::string_view id = {}, std::string_view attributes = {}) {
    body_ << "<g";
    if (!id.empty()) body_ << " id=\"" << escape(id) << "\"";
    if (!attributes.empty()) body_ << " " << attributes;
    body_ << ">\n";
  }
  void end_group() { body_ << "</g>\n"; }
  /// A `<title>`, the tooltip and accessible name of the enclosing element.
  void title(std::string_view s) { body_ << "<title>" << escape(s) << "</title>\n"; }
  /// Verbatim markup, e.g. a `<clipPath>` built by the caller.
  void raw(std::string_view markup) { body_ << markup; }

  void rect(double x, double y, double w, double h, const Style& s) {
    body_ << "<rect x=\"" << number(x) << "\" y=\"" << number(y) << "\" width=\""
          << number(std::max(0.0, w)) << "\" height=\"" << number(std::max(0.0, h)) << "\""
          << style_attrs(s) << "/>\n";
  }
  void circle(double cx, double cy, double r, const Style& s) {
    body_ << "<circle cx=\"" << number(cx) << "\" cy=\"" << number(cy) << "\" r=\"" << number(r)
          << "\"" << style_attrs(s) << "/>\n";
  }
  /// A `<path>` with the path data `d`.
  void path(std::string_view d, const Style& s) {
    body_ << "<path d=\"" << d << "\"" << style_attrs(s) << "/>\n";
  }
  /// An open polyline with round joins and caps.
  void polyline(const std::vector<std::pair<double, double>>& points, const Style& s) {
    if (points.empty()) return;
    body_ << "<polyline points=\"" << point_list(points) << "\"" << style_attrs(s)
          << " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
  }

  void rect(double x, double y, double w, double h, std::string_view fill,
            std::string_view stroke = "none", double opacity = 1) {
    body_ << "<rect x=\"" << number(x) << "\" y=\"" << number(y) << "\" width=\""
          << number(std::max(0.0, w)) << "\" height=\"" << number(std::max(0.0, h)) << "\" fill=\""
          << fill << "\" stroke=\"" << stroke << "\"" << opacity_attr(opacity) << "/>\n";
  }
  void line(double x1, double y1, double x2, double y2, std::string_view stroke, double width = 1,
            std::string_view dash = {}) {
    body_ << "<line x1=\"" << number(x1) << "\" y1=\"" << number(y1) << "\" x2=\"" << number(x2)
          << "\" y2=\"" << number(y2) << "\" stroke=\"" << stroke << "\" stroke-width=\""
          << number(width) << "\"";
    if (!dash.empty()) body_ << " stroke-dasharray=\"" << dash << "\"";
    body_ << "/>\n";
  }
  void polyline(const std::vector<std::pair<double, double>>& points, std::string_view stroke,
                double width = 1.5) {
    if (points.empty()) return;
    body_ << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << number(width)
          << "\" stroke-linejoin=\"round\" points=\"" << point_list(points) << "\"/>\n";
  }
  void polygon(const std::vector<std::pair<double, double>>& points, std::string_view fill,
               double opacity = 1) {
    if (points.empty()) return;
    body_ << "<polygon fill=\"" << fill << "\" stroke=\"none\"" << opacity_attr(opacity)
          << " points=\"" << point_list(points) << "\"/>\n";
  }
  void circle(double cx, double cy, double r, std::string_view fill,
              std::string_view stroke = "none", double opacity = 1) {
    body_ << "<circle cx=\"" << number(cx) << "\" cy=\"" << number(cy) << "\" r=\"" << number(r)
          << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\"" << opacity_attr(opacity)
          << "/>\n";
  }
  /// Text at (x, y); `anchor` start, middle or end; `rotate` degrees about (x, y); `fill`
  /// empty for black.
  void text(double x, double y, std::string_view s, double size = 12,
            std::string_view anchor = "middle", double rotate = 0, bool bold = false,
            std::string_view fill = {}) {
    body_ << "<text x=\"" << number(x) << "\" y=\"" << number(y) << "\" font-size=\""
          << number(size) << "\" text-anchor=\"" << anchor << "\"";
    if (bold) body_ << " font-weight=\"bold\"";
    if (!fill.empty()) body_ << " fill=\"" << fill << "\"";
    if (rotate != 0)
      body_ << " transform=\"rotate(" << number(rotate) << " " << number(x) << " " << number(y)
            << ")\"";
    body_ << ">" << escape(s) << "</text>\n";
  }

  std::string str() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << number(width_)
        << "\" height=\"" << number(height_) << "\" viewBox=\"0 0 " << number(width_) << " "
        << number(height_) << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
        << "<rect x=\"0\" y=\"0\" width=\"" << number(width_) << "\" height=\"" << number(height_)
        << "\" fill=\"white\"/>\n"
        << body_.str() << "</svg>\n";
    return out.str();
  }

 private:
  static std::string style_attrs(const Style& s) {
    std::string out = " fill=\"" + std::string(s.fill) + "\"" + opacity_attr(s.opacity);
    out += " stroke=\"" + std::string(s.stroke) + "\"";
    if (s.stroke != "none") {
      out += " stroke-width=\"" + number(s.stroke_width) + "\"";
      if (!s.dash.empty()) out += " stroke-dasharray=\"" + std::string(s.dash) + "\"";
    }
    return out;
  }
  static std::string opacity_attr(double opacity) {
    return opacity < 1 ? " fill-opacity=\"" + number(opacity) + "\"" : std::string();
  }
  static std::string point_list(const std::vector<std::pair<double, double>>& points) {
    std::string s;
    for (const auto& [x, y] : points) {
      if (!s.empty()) s += ' ';
      s += number(x) + "," + number(y);
    }
    return s;
  }

  double width_, height_;
  std::ostringstream body_;
};

/// About `target` round tick values covering [lo, hi] (steps 1, 2 or 5 times a power of 10).
inline std::vector<double> nice_ticks(double lo, double hi, int target = 5) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

/// Decimals that tell the ticks apart.
inline int tick_digits(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 2;
  const double step = ticks[1] - ticks[0];
  return std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
}

/// The quantile q of sorted values (linear interpolation between order statistics).
inline double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

/// A panel's plotting area in pixels and the data range it shows.
struct Frame {
  double left, top, width, height;
  double x0, x1, y0, y1;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

/// Grid lines, the y axis with ticks and label, the frame and the title of a panel.
inline void draw_y_axis(Canvas& c, const Frame& f, std::string_view ylabel,
                        std::string_view title) {
  const auto ticks = nice_ticks(f.y0, f.y1);
  const int digits = tick_digits(ticks);
  for (double t : ticks) {
    const double y = f.py(t);
    c.line(f.left, y, f.left + f.width, y, "#dddddd");
    c.text(f.left - 5, y + 4, number(t, digits), 10, "end");
  }
  c.rect(f.left, f.top, f.width, f.height, "none", "#444444");
  c.text(f.left - 36, f.top + f.height / 2, ylabel, 11, "middle", -90);
  c.text(f.left + f.width / 2, f.top - 8, title, 13, "middle", 0, true);
}

/// The x axis of a numeric panel.
inline void draw_x_axis(Canvas& c, const Frame& f, std::string_view xlabel) {
  const auto ticks = nice_ticks(f.x0, f.x1);
  const int digits = tick_digits(ticks);
  for (double t : ticks) {
    const double x = f.px(t);
    c.line(x, f.top, x, f.top + f.height, "#eeeeee");
    c.line(x, f.top + f.height, x, f.top + f.height + 4, "#444444");
    c.text(x, f.top + f.height + 16, number(t, digits), 10);
  }
  c.text(f.left + f.width / 2, f.top + f.height + 32, xlabel, 11);
}

/// Panel geometry shared by the figures: up to three panels a row.
struct Layout {
  static constexpr double panel_width = 300, panel_height = 230;
  static constexpr double margin_left = 60, margin_right = 20, margin_top = 60, margin_bottom = 50;
  std::size_t panels, columns, rows;
  explicit Layout(std::size_t n)
      : panels(std::max<std::size_t>(n, 1)),
        columns(std::min<std::size_t>(panels, 3)),
        rows((panels + columns - 1) / columns) {}
  double cell_width() const { return margin_left + panel_width + margin_right; }
  double cell_height() const { return margin_top + panel_height + margin_bottom; }
  double width() const { return static_cast<double>(columns) * cell_width(); }
  double height(double extra) const {
    return 30 + static_cast<double>(rows) * cell_height() + extra;
  }
  Frame frame(std::size_t i, double x0, double x1, double y0, double y1) const {
    const double col = static_cast<double>(i % columns), row = static_cast<double>(i / columns);
    return {col * cell_width() + margin_left,
            30 + row * cell_height() + margin_top,
            panel_width,
            panel_height,
            x0,
            x1,
            y0,
            y1};
  }
};

/// One box of a box plot.
struct BoxGroup {
  std::string label;
  std::string color;
  std::vector<double> values;
};

struct BoxPanel {
  std::string title;
  std::vector<BoxGroup> groups;
};

/// \brief Box plots, one panel per entry: the box spans the quartiles, the bar is the median,
/// whiskers reach the furthest values within 1.5 interquartile ranges, and every value is
/// drawn as a dot (jittered horizontally, deterministically). y runs over [y0, y1].
inline std::string box_figure(std::string_view title, const std::vector<BoxPanel>& panels,
                              std::string_view ylabel, double y0, double y1) {
  const Layout layout(panels.size());
  Canvas c(layout.width(), layout.height(0));
  c.text(layout.width() / 2, 22, title, 15, "middle", 0, true);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const BoxPanel& panel = panels[p];
    const double n = static_cast<double>(std::max<std::size_t>(panel.groups.size(), 1));
    const Frame f = layout.frame(p, 0, n, y0, y1);
    draw_y_axis(c, f, ylabel, panel.title);
    for (std::size_t g = 0; g < panel.groups.size(); ++g) {
      const BoxGroup& group = panel.groups[g];
      const double center = f.px(static_cast<double>(g) + 0.5);
      const double half = std::min(30.0, f.width / n * 0.3);
      c.text(center, f.top + f.height + 16, group.label, 11);
      c.text(center, f.top + f.height + 30, "n = " + std::to_string(group.values.size()), 9);
      if (group.values.empty()) continue;
      std::vector<double> v = group.values;
      std::sort(v.begin(), v.end());
      const double q1 = quantile(v, 0.25), q2 = quantile(v, 0.5), q3 = quantile(v, 0.75);
      const double iqr = q3 - q1;
      double lo = q1, hi = q3;
      for (double x : v) {
        if (x >= q1 - 1.5 * iqr) lo = std::min(lo, x);
        if (x <= q3 + 1.5 * iqr) hi = std::max(hi, x);
      }
      c.line(center, f.py(lo), center, f.py(q1), group.color, 1.2);
      c.line(center, f.py(q3), center, f.py(hi), group.color, 1.2);
      c.line(center - half / 2, f.py(lo), center + half / 2, f.py(lo), group.color, 1.2);
      c.line(center - half / 2, f.py(hi), center + half / 2, f.py(hi), group.color, 1.2);
      c.rect(center - half, f.py(q3), 2 * half, f.py(q1) - f.py(q3), group.color, group.color,
             0.25);
      c.line(center - half, f.py(q2), center + half, f.py(q2), group.color, 2.5);
      for (std::size_t i = 0; i < group.values.size(); ++i) {
        // A fixed low-discrepancy jitter in [-0.8, 0.8] box half-widths.
        const double jitter =
            (std::fmod(static_cast<double>(i) * 0.618033988749895, 1.0) - 0.5) * 1.6 * half;
        c.circle(center + jitter, f.py(group.values[i]), 2.2, group.color, "none", 0.6);
      }
    }
  }
  return c.str();
}

/// One line of a line panel, with an optional band (lower and upper y at the same x).
struct Series {
  std::string label;
  std::string color;
  std::vector<std::pair<double, double>> points;
  std::vector<std::pair<double, double>> band_low, band_high;
};

struct LinePanel {
  std::string title;
  std::vector<Series> series;
};

/// \brief Lines over x in [0, max x of the panel], y over [y0, y1], one panel per entry, and
/// a legend of the series' labels under the panels (in first-seen order).
inline std::string line_figure(std::string_view title, const std::vector<LinePanel>& panels,
                               std::string_view xlabel, std::string_view ylabel, double y0,
                               double y1) {
  const Layout layout(panels.size());
  std::vector<std::pair<std::string, std::string>> legend;  // label, colour
  for (const LinePanel& p : panels)
    for (const Series& s : p.series)
      if (std::none_of(legend.begin(), legend.end(),
                       [&](const auto& l) { return l.first == s.label; }))
        legend.emplace_back(s.label, s.color);
  Canvas c(layout.width(), layout.height(30));
  c.text(layout.width() / 2, 22, title, 15, "middle", 0, true);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const LinePanel& panel = panels[p];
    double x1 = 0;
    for (const Series& s : panel.series)
      for (const auto& pt : s.points) x1 = std::max(x1, pt.first);
    if (!(x1 > 0)) x1 = 1;
    const Frame f = layout.frame(p, 0, x1, y0, y1);
    draw_y_axis(c, f, ylabel, panel.title);
    draw_x_axis(c, f, xlabel);
    const auto to_px = [&](const std::vector<std::pair<double, double>>& pts) {
      std::vector<std::pair<double, double>> out;
      out.reserve(pts.size());
      for (const auto& [x, y] : pts) out.emplace_back(f.px(x), f.py(std::clamp(y, y0, y1)));
      return out;
    };
    for (const Series& s : panel.series) {
      if (s.band_low.empty() || s.band_low.size() != s.band_high.size()) continue;
      std::vector<std::pair<double, double>> outline = to_px(s.band_low);
      const auto upper = to_px(s.band_high);
      outline.insert(outline.end(), upper.rbegin(), upper.rend());
      c.polygon(outline, s.color, 0.15);
    }
    for (const Series& s : panel.series) c.polyline(to_px(s.points), s.color, 2);
  }
  double x = 20;
  const double y = layout.height(30) - 18;
  for (const auto& [label, col] : legend) {
    c.line(x, y - 4, x + 24, y - 4, col, 3);
    c.text(x + 30, y, label, 12, "start");
    x += 40 + 8.0 * static_cast<double>(label.size());
  }
  return c.str();
}

}  // namespace sabpi::cli::svg
