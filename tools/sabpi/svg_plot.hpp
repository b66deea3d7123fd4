// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The figures of `sabpi bench plot`: panels of box plots, one box per group, and panels of
/// lines with an optional band, drawn with the library's SVG writer (<sabpi/viz/svg.hpp>).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sabpi/viz/svg.hpp>

namespace sabpi::cli::svg {

using viz::Canvas;
using viz::color;
using viz::escape;
using viz::Frame;
using viz::nice_ticks;
using viz::number;
using viz::quantile;
using viz::Style;
using viz::tick_digits;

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
  // Wide enough for the title (Helvetica averages about 0.56 em), which names the grid.
  const double width = std::max(layout.width(), 0.6 * 15 * static_cast<double>(title.size()) + 20);
  Canvas c(width, layout.height(0));
  c.text(width / 2, 22, title, 15, "middle", 0, true);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const BoxPanel& panel = panels[p];
    const double n = static_cast<double>(std::max<std::size_t>(panel.groups.size(), 1));
    // A margin of 3% above and below, so that values at y0 or y1 stay off the frame.
    const double pad = 0.03 * (y1 - y0);
    const Frame f = layout.frame(p, 0, n, y0 - pad, y1 + pad);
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
  // Wide enough for the title (Helvetica averages about 0.56 em), which names the grid.
  const double width = std::max(layout.width(), 0.6 * 15 * static_cast<double>(title.size()) + 20);
  Canvas c(width, layout.height(30));
  c.text(width / 2, 22, title, 15, "middle", 0, true);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const LinePanel& panel = panels[p];
    double x1 = 0;
    for (const Series& s : panel.series)
      for (const auto& pt : s.points) x1 = std::max(x1, pt.first);
    if (!(x1 > 0)) x1 = 1;
    // A margin of 3% above and below: a curve that stays at y0 (a value of 0) or y1 runs
    // clear of the frame instead of under it.
    const double pad = 0.03 * (y1 - y0);
    const Frame f = layout.frame(p, 0, x1, y0 - pad, y1 + pad);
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
    // Earlier series are drawn wider, so that curves that coincide (e.g. all at 0) show as
    // nested stripes instead of the last one hiding the others.
    const std::size_t n = panel.series.size();
    for (std::size_t k = 0; k < n; ++k)
      c.polyline(to_px(panel.series[k].points), panel.series[k].color,
                 2 + 2.5 * static_cast<double>(n - 1 - k));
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
