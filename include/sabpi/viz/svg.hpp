// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A small SVG writer: a `Canvas` built element by element, the styles and the panel frames of
/// sabpi's pictures (viz/policy_svg.hpp) and of the `sabpi bench plot` figures. No dependency
/// beyond the standard library; the output is a self-contained SVG 1.1 document.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sabpi::viz {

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

}  // namespace sabpi::viz
