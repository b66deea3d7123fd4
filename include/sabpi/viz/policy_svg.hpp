// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Pictures of a problem and its policy, for any problem whose dynamics is
/// `DrawableDynamics` (viz/workspace.hpp): the pictures of `sabpi plan --svg` and `--svg-tree`.
///
///     #include <sabpi/viz/policy_svg.hpp>
///     std::ofstream("policy.svg") << sabpi::viz::policy_svg(problem, solver.policy(), {"title"});
///
/// `policy_svg` draws the workspace in the style of the paper's figures: hard obstacles (red),
/// labelled regions (translucent, named), observation regions (yellow, dashed), the start
/// (blue dot), and the policy's trajectories, re-integrated from its controls with the
/// problem's dynamics, one colour per branch (a branch is the path from the start to one stop,
/// i.e. one combination of observation outcomes), with each branch's probability in the
/// legend. A 2-D workspace gets one view; a 3-D one (the quadcopter) a top view (x, y) and a
/// side view (x, z). Resources (`Workspace<D>::resources`, such as fuel) are printed at every
/// branch's stop. `policy_tree_svg` draws the policy tree itself: its branch points and
/// stops with their beliefs and values, the edges labelled with the outcomes observed and
/// their probabilities (and the resources at each node).
///
/// Both pictures stay bounded whatever the policy: at most `max_branches` branches (the most
/// probable) are drawn, and the picture says how many were left out and their total
/// probability. Colours are fixed constants below, so that tests can look for them in a
/// rendered image.
///
/// What is drawn comes from the problem itself: the workspace axes and resources from
/// `Workspace<D>`; the panels span the problem's sampling box on those axes; the labelled and
/// observation regions are the belief model's (`labeled_regions()`, `observation_regions()`,
/// each a `sabpi::Region`: boxes, balls, half-balls, half-spaces over state coordinates); hard
/// obstacles are the complement of the dynamics' `free_space()` where it has one (as
/// `WithObstacles` does), found by sampling it on a pixel grid.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <sabpi/geometry/region.hpp>
#include <sabpi/policy/policy.hpp>
#include <sabpi/problem/problem.hpp>
#include <sabpi/viz/svg.hpp>
#include <sabpi/viz/workspace.hpp>

namespace sabpi::viz {

/// Hard obstacles (states `free_space()` rejects), opaque.
inline constexpr const char* obstacle_color = "#dd3333";
/// Observation regions: yellow, translucent, with a dashed darker outline.
inline constexpr const char* observation_fill = "#ffe14d";
inline constexpr const char* observation_stroke = "#b09000";
/// The start marker.
inline constexpr const char* start_color = "#1f4fd0";
/// The workspace panels' background.
inline constexpr const char* panel_background = "#fbfcf8";

/// Labelled region i's fill (translucent); index i wraps around.
inline const char* region_color(std::size_t i) {
  static constexpr const char* palette[] = {"#7fd17f", "#7fa7e0", "#c9a0dc", "#f4a582",
                                            "#a6d8d8", "#bababa", "#e0c080", "#f0b0d0"};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

/// The most branches a picture draws (the most probable ones); each gets its own colour.
inline constexpr std::size_t max_branches = 12;

/// Branch `rank`'s colour (0: the most probable): opaque, dark enough on white, and far from
/// the obstacle, region and observation colours above.
inline const char* branch_color(std::size_t rank) {
  static constexpr const char* palette[max_branches] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7",
                                                        "#56b4e9", "#6a3d9a", "#8c510a", "#000000",
                                                        "#01665e", "#7f7f00", "#d55e00", "#5e5e9e"};
  return palette[rank % max_branches];
}

/// One branch of a policy: the path from node 0 to the stop `leaf`.
struct Branch {
  std::size_t leaf = 0;
  double probability = 0;  ///< product of the outcome probabilities along the path
  double success = 0;      ///< the stop's accepted mass: P(task satisfied | this branch)
};

/// The policy's parents (node 0 is its own) and its branches, most probable first.
struct BranchIndex {
  std::vector<std::size_t> parent;
  std::vector<Branch> branches;   ///< every stop, most probable first (ties: by node id)
  std::vector<std::size_t> rank;  ///< rank[n]: best rank of a drawn branch through n
  std::size_t drawn = 0;          ///< branches [0, drawn) are drawn
  double hidden_probability = 0;  ///< total probability of the branches not drawn
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
};

template <class S, class C>
BranchIndex index_branches(const Policy<S, C>& policy, std::size_t cap = max_branches) {
  BranchIndex ix;
  const std::size_t n = policy.size();
  ix.parent.assign(n, 0);
  std::vector<double> reach(n, 0.0);
  if (n > 0) reach[0] = 1;
  // Children always follow their parent (Policy's invariant): one forward sweep.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& node = policy.node(i);
    for (std::uint32_t c = node.first_child; c < node.first_child + node.num_children; ++c) {
      ix.parent[c] = i;
      reach[c] = reach[i] * policy.node(c).probability;
    }
    if (!node.acts || node.num_children == 0) ix.branches.push_back({i, reach[i], node.accepted});
  }
  std::stable_sort(ix.branches.begin(), ix.branches.end(),
                   [](const Branch& a, const Branch& b) { return a.probability > b.probability; });
  ix.drawn = std::min(cap, ix.branches.size());
  for (std::size_t b = ix.drawn; b < ix.branches.size(); ++b)
    ix.hidden_probability += ix.branches[b].probability;
  ix.rank.assign(n, BranchIndex::none);
  for (std::size_t b = 0; b < ix.drawn; ++b) ix.rank[ix.branches[b].leaf] = b;
  for (std::size_t i = n; i-- > 1;)
    ix.rank[ix.parent[i]] = std::min(ix.rank[ix.parent[i]], ix.rank[i]);
  return ix;
}

/// "region: outcome" for each observation taken on arrival at node i (empty if none).
template <class S, class C, class M>
std::vector<std::string> observations_at(const Policy<S, C>& policy, const M& model,
                                         const BranchIndex& ix, std::size_t i) {
  std::vector<std::string> out;
  const auto& node = policy.node(i);
  if (!node.observed) return out;
  const auto& regions = model.observation_regions();
  const std::uint64_t fresh =
      i == 0 ? node.memory : node.memory & ~policy.node(ix.parent[i]).memory;
  std::uint32_t code = node.outcome;
  for (std::uint64_t bits = fresh; bits; bits &= bits - 1) {
    const auto k = static_cast<std::size_t>(std::countr_zero(bits));
    if (k >= regions.size()) break;
    const auto& names = regions[k].model.outcome_names;
    const auto radix = static_cast<std::uint32_t>(std::max<std::size_t>(names.size(), 1));
    out.push_back(regions[k].name + ": " + (names.empty() ? "?" : names[code % radix]));
    code /= radix;
  }
  return out;
}

/// The path data of a diamond of half-diagonal r around (x, y), the mark of an observation.
inline std::string diamond(double x, double y, double r) {
  return "M " + number(x) + " " + number(y - r) + " L " + number(x + r) + " " + number(y) + " L " +
         number(x) + " " + number(y + r) + " L " + number(x - r) + " " + number(y) + " Z";
}

/// `parts` joined by ", " into lines of at most `width` characters (a longer part gets a line
/// of its own, cut), at most `max_lines` of them, the last ending in "..." if parts remain.
inline std::vector<std::string> wrap(const std::vector<std::string>& parts, std::size_t width,
                                     std::size_t max_lines) {
  std::vector<std::string> lines;
  std::string line;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string piece = parts[i] + (i + 1 < parts.size() ? "," : "");
    if (!line.empty() && line.size() + 1 + piece.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + piece;
  }
  if (!line.empty()) lines.push_back(line);
  for (auto& l : lines)
    if (l.size() > width) l = l.substr(0, width - 3) + "...";
  if (lines.size() > max_lines) {
    lines.resize(max_lines);
    lines.back() = lines.back().substr(0, std::min(lines.back().size(), width - 4)) + " ...";
  }
  return lines;
}

/// A rough width in pixels of `s` at font size `size` (Helvetica averages about 0.55 em).
inline double text_width(std::string_view s, double size) {
  return 0.56 * size * static_cast<double>(s.size());
}

/// `s`, cut to at most `n` characters with a trailing "...".
inline std::string clip_text(std::string s, std::size_t n) {
  if (s.size() > n) s = s.substr(0, n > 3 ? n - 3 : 0) + "...";
  return s;
}

namespace detail {

/// A primitive region seen in a view: nothing (it does not constrain the view's axes), an
/// axis-aligned rectangle, a disc or a half-disc. Coordinates are data units of the view.
struct Everywhere {};
struct Rect {
  double h0, h1, v0, v1;
};
struct Disc {
  double ch, cv, r;
  int cut = -1;  ///< -1: a full disc; 0: cut normal to h; 1: cut normal to v
  bool upper = true;
};
using Shape = std::variant<Everywhere, Rect, Disc>;

/// The view: which state coordinates run right (h) and up (v), the data range and the panel.
struct View {
  int h = 0, v = 1;  ///< the state coordinates that run right and up
  std::string name;
  Frame frame;
  std::string_view h_name = "x", v_name = "y";
  int depth = -1;  ///< the state coordinate the view looks along (3-D), or -1
  double depth_lo = 0, depth_hi = 0;
};

inline double clamp_to(double x, double lo, double hi) {
  return std::clamp(x, lo, hi);
}

/// Index of state coordinate `axis` among `axes`, or -1.
inline int find_axis(const Axes& axes, int axis) {
  for (int i = 0; i < axes.count; ++i)
    if (axes[i] == axis) return i;
  return -1;
}

inline Shape project(const Box& b, const View& view) {
  const Frame& f = view.frame;
  const int ih = find_axis(b.axes, view.h), iv = find_axis(b.axes, view.v);
  if (ih < 0 && iv < 0) return Everywhere{};
  Rect r{f.x0, f.x1, f.y0, f.y1};
  if (ih >= 0) {
    r.h0 = b.lo[static_cast<std::size_t>(ih)];
    r.h1 = b.hi[static_cast<std::size_t>(ih)];
  }
  if (iv >= 0) {
    r.v0 = b.lo[static_cast<std::size_t>(iv)];
    r.v1 = b.hi[static_cast<std::size_t>(iv)];
  }
  return r;
}

inline Shape project_ball(const Ball& b, const View& view, int cut_axis, bool upper) {
  const Frame& f = view.frame;
  const int ih = find_axis(b.axes, view.h), iv = find_axis(b.axes, view.v);
  if (ih < 0 && iv < 0) return Everywhere{};
  const double r = b.radius;
  if (ih >= 0 && iv >= 0) {
    const double ch = b.center[static_cast<std::size_t>(ih)];
    const double cv = b.center[static_cast<std::size_t>(iv)];
    const int cut = cut_axis == view.h ? 0 : cut_axis == view.v ? 1 : -1;
    return Disc{ch, cv, r, cut, upper};
  }
  // One view axis: the projection is a strip, cut in half if that axis is the cut.
  const int i = ih >= 0 ? ih : iv;
  const double c = b.center[static_cast<std::size_t>(i)];
  double lo = c - r, hi = c + r;
  if (b.axes[i] == cut_axis) (upper ? lo : hi) = c;
  if (ih >= 0) return Rect{lo, hi, f.y0, f.y1};
  return Rect{f.x0, f.x1, lo, hi};
}

inline Shape project(const Ball& b, const View& view) {
  return project_ball(b, view, -1, true);
}

inline Shape project(const HalfBall& b, const View& view) {
  return project_ball(b.ball, view, b.ball.axes[b.cut], b.upper);
}

inline Shape project(const Halfspace& s, const View& view) {
  const Frame& f = view.frame;
  const double inf = std::numeric_limits<double>::infinity();
  if (s.axis == view.h) return Rect{s.above ? s.value : -inf, s.above ? inf : s.value, f.y0, f.y1};
  if (s.axis == view.v) return Rect{f.x0, f.x1, s.above ? s.value : -inf, s.above ? inf : s.value};
  return Everywhere{};
}

/// The shape's outline as SVG markup with the given style attributes, or "" if empty.
inline std::string shape_markup(const Shape& shape, const View& view, std::string_view attrs) {
  const Frame& f = view.frame;
  if (const auto* r = std::get_if<Rect>(&shape)) {
    const double h0 = clamp_to(r->h0, f.x0, f.x1), h1 = clamp_to(r->h1, f.x0, f.x1);
    const double v0 = clamp_to(r->v0, f.y0, f.y1), v1 = clamp_to(r->v1, f.y0, f.y1);
    if (!(h1 > h0) || !(v1 > v0)) return {};
    return "<rect x=\"" + number(f.px(h0)) + "\" y=\"" + number(f.py(v1)) + "\" width=\"" +
           number(f.px(h1) - f.px(h0)) + "\" height=\"" + number(f.py(v0) - f.py(v1)) + "\" " +
           std::string(attrs) + "/>\n";
  }
  if (const auto* d = std::get_if<Disc>(&shape)) {
    const double cx = f.px(d->ch), cy = f.py(d->cv);
    const double r = d->r * f.width / (f.x1 - f.x0);
    if (d->cut < 0)
      return "<circle cx=\"" + number(cx) + "\" cy=\"" + number(cy) + "\" r=\"" + number(r) +
             "\" " + std::string(attrs) + "/>\n";
    // The half on the upper (larger-coordinate) or lower side of the cut; SVG's y runs down.
    double x0 = cx, y0 = cy - r, x1 = cx, y1 = cy + r;  // cut normal to h: a vertical chord
    int sweep = d->upper ? 1 : 0;
    if (d->cut == 1) {  // cut normal to v: a horizontal chord
      x0 = cx - r, y0 = cy, x1 = cx + r, y1 = cy;
      sweep = d->upper ? 1 : 0;
    }
    return "<path d=\"M " + number(x0) + " " + number(y0) + " A " + number(r) + " " + number(r) +
           " 0 0 " + std::to_string(sweep) + " " + number(x1) + " " + number(y1) + " Z\" " +
           std::string(attrs) + "/>\n";
  }
  return {};
}

/// The centre of a shape's visible part, in pixels (for its name).
inline std::pair<double, double> shape_center(const Shape& shape, const View& view) {
  const Frame& f = view.frame;
  if (const auto* r = std::get_if<Rect>(&shape)) {
    const double h0 = clamp_to(r->h0, f.x0, f.x1), h1 = clamp_to(r->h1, f.x0, f.x1);
    const double v0 = clamp_to(r->v0, f.y0, f.y1), v1 = clamp_to(r->v1, f.y0, f.y1);
    return {f.px(0.5 * (h0 + h1)), f.py(0.5 * (v0 + v1))};
  }
  if (const auto* d = std::get_if<Disc>(&shape)) {
    const double r = d->r * f.width / (f.x1 - f.x0);
    double x = f.px(d->ch), y = f.py(d->cv);
    if (d->cut == 1) y += (d->upper ? -0.45 : 0.45) * r;
    if (d->cut == 0) x += (d->upper ? 0.45 : -0.45) * r;
    return {x, y};
  }
  return {f.left + f.width / 2, f.top + f.height / 2};
}

/// Draws `region` in `view` (clauses unioned, each clause's primitives intersected with
/// clip paths); returns where its name goes, or nothing if the region does not constrain
/// the view's axes (e.g. "fuel >= 0") and so is not drawn.
inline std::optional<std::pair<double, double>> draw_region(Canvas& c, const Region& region,
                                                            const View& view,
                                                            std::string_view attrs,
                                                            std::size_t& clip_ids) {
  std::optional<std::pair<double, double>> label;
  for (const auto& clause : region.clauses) {
    std::vector<Shape> shapes;
    for (const auto& p : clause) {
      Shape s = std::visit([&](const auto& prim) { return project(prim, view); }, p);
      if (!std::holds_alternative<Everywhere>(s)) shapes.push_back(s);
    }
    if (shapes.empty()) continue;
    // Rectangles intersect exactly; other shapes clip the first one.
    Rect box{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    std::vector<Shape> rest;
    bool any_rect = false;
    for (const Shape& s : shapes) {
      if (const auto* r = std::get_if<Rect>(&s)) {
        box = {std::max(box.h0, r->h0), std::min(box.h1, r->h1), std::max(box.v0, r->v0),
               std::min(box.v1, r->v1)};
        any_rect = true;
      } else {
        rest.push_back(s);
      }
    }
    if (any_rect) {
      if (rest.empty())
        rest.push_back(box);
      else
        rest.insert(rest.begin() + 1, box);
    }
    const std::string first = shape_markup(rest.front(), view, attrs);
    if (first.empty()) continue;
    for (std::size_t k = 1; k < rest.size(); ++k) {
      const std::string id = "clip" + std::to_string(++clip_ids);
      c.raw("<clipPath id=\"" + id + "\">" + shape_markup(rest[k], view, "") + "</clipPath>\n");
      c.begin_group({}, "clip-path=\"url(#" + id + ")\"");
    }
    c.raw(first);
    for (std::size_t k = 1; k < rest.size(); ++k) c.end_group();
    if (!label) label = shape_center(rest.front(), view);
  }
  return label;
}

/// Names placed so far in a panel, and the markers drawn (stops, observations, the start), to
/// keep names from landing on each other or on a marker.
class Labels {
 public:
  /// A marker of radius `r` at (x, y) that no name may cover.
  void block(double x, double y, double r) { placed_.push_back({{}, x, y + 3, 2 * r + 4}); }

  /// Where `text` goes near (x, y): moved down a line while it would overlap another name;
  /// nothing if the same text is already there (a region both labelled and observed).
  std::optional<std::pair<double, double>> place(std::string_view text, double x, double y) {
    const double w = 5.5 * static_cast<double>(text.size());
    for (int tries = 0; tries < 8; ++tries) {
      bool clash = false;
      for (const auto& l : placed_) {
        if (!l.text.empty() && l.text == text && std::abs(l.x - x) < 4 && std::abs(l.y - y) < 12)
          return {};
        if (std::abs(l.y - y) < 11 && std::abs(l.x - x) < 0.5 * (w + l.w)) clash = true;
      }
      if (!clash) {
        placed_.push_back({std::string(text), x, y, w});
        return std::pair{x, y};
      }
      y += 11;
    }
    placed_.push_back({std::string(text), x, y, w});
    return std::pair{x, y};
  }

 private:
  struct Placed {
    std::string text;
    double x, y, w;
  };
  std::vector<Placed> placed_;
};

/// Obstacle cells of a view as merged rectangles (pixel units): the cells of a grid of about
/// one pixel whose centre, for some sampled depth (3-D), `free` rejects.
template <class State, class Free>
std::vector<std::array<double, 4>> obstacle_rects(const View& view, const State& like,
                                                  const Free& free, int depth_axis, double depth_lo,
                                                  double depth_hi) {
  const Frame& f = view.frame;
  const auto nx = static_cast<int>(std::ceil(f.width)), ny = static_cast<int>(std::ceil(f.height));
  const int depth_samples = depth_axis < 0 ? 1 : 41;
  std::vector<std::array<double, 4>> rects;  // x, y, w, h in pixels
  // Runs of blocked cells per row; a run identical to the one above extends that rectangle.
  std::vector<std::pair<int, int>> above;
  std::vector<std::size_t> above_rect;
  State x = like;
  for (int j = 0; j < ny; ++j) {
    const double v = f.y1 - (j + 0.5) * (f.y1 - f.y0) / ny;
    std::vector<std::pair<int, int>> runs;
    int start = -1;
    for (int i = 0; i <= nx; ++i) {
      bool blocked = false;
      if (i < nx) {
        x[view.h] = f.x0 + (i + 0.5) * (f.x1 - f.x0) / nx;
        x[view.v] = v;
        for (int d = 0; d < depth_samples && !blocked; ++d) {
          if (depth_axis >= 0)
            x[depth_axis] = depth_lo + (depth_hi - depth_lo) * d / (depth_samples - 1);
          blocked = !static_cast<bool>(free(x));
        }
      }
      if (blocked && start < 0) start = i;
      if (!blocked && start >= 0) {
        runs.emplace_back(start, i);
        start = -1;
      }
    }
    std::vector<std::size_t> run_rect;
    for (const auto& run : runs) {
      const auto it = std::find(above.begin(), above.end(), run);
      if (it != above.end()) {
        const std::size_t r = above_rect[static_cast<std::size_t>(it - above.begin())];
        rects[r][3] += f.height / ny;
        run_rect.push_back(r);
      } else {
        rects.push_back({f.left + run.first * f.width / nx, f.top + j * f.height / ny,
                         (run.second - run.first) * f.width / nx, f.height / ny});
        run_rect.push_back(rects.size() - 1);
      }
    }
    above = std::move(runs);
    above_rect = std::move(run_rect);
  }
  return rects;
}

/// Ticks, grid and axis names of a workspace panel.
inline void draw_workspace_axes(Canvas& c, const View& view) {
  const Frame& f = view.frame;
  const auto xt = nice_ticks(f.x0, f.x1, 10), yt = nice_ticks(f.y0, f.y1, 10);
  const int xd = tick_digits(xt), yd = tick_digits(yt);
  for (double t : xt) {
    c.line(f.px(t), f.top, f.px(t), f.top + f.height, "#eeeeee");
    c.text(f.px(t), f.top + f.height + 13, number(t, xd), 9, "middle", 0, false, "#666666");
  }
  for (double t : yt) {
    c.line(f.left, f.py(t), f.left + f.width, f.py(t), "#eeeeee");
    c.text(f.left - 5, f.py(t) + 3, number(t, yd), 9, "end", 0, false, "#666666");
  }
  c.text(f.left + f.width / 2, f.top + f.height + 27, std::string(view.h_name), 10);
  c.text(f.left - 24, f.top + f.height / 2, std::string(view.v_name), 10, "middle", -90);
  c.text(f.left, f.top - 7, view.name, 12, "start", 0, true);
}

}  // namespace detail

/// What the caption of a picture says besides the problem's name.
struct PictureInfo {
  std::string title;     ///< first line, e.g. "fork: SaBPI policy"
  std::string subtitle;  ///< second line, e.g. the command's seed and iterations
};

/// \brief The workspace with the policy's trajectories, one colour per branch (see the file
/// comment). The document has groups with ids "workspace-top" (and "workspace-side" for a
/// 3-D workspace), each holding obstacles, regions and trajectories, and "legend".
template <DrawableDynamics D, class M>
std::string policy_svg(const Problem<D, M>& problem,
                       const Policy<typename D::State, typename D::Control>& policy,
                       const PictureInfo& info) {
  using State = typename D::State;
  using W = Workspace<D>;
  const auto& dyn = problem.dynamics;
  const auto& model = problem.model;
  constexpr int dims = workspace_dims_v<D>;
  constexpr int ax = W::axes[0], ay = W::axes[1];
  const auto short_name = [](std::string_view n) { return n.substr(0, n.find(' ')); };

  // Panels: 440 px across the widest axis, the same scale in every view.
  const double range_x = problem.sample_upper[ax] - problem.sample_lower[ax];
  const double range_y = problem.sample_upper[ay] - problem.sample_lower[ay];
  const double scale = std::min(440 / range_x, 440 / range_y);
  const double left = 50, top = 62;
  std::vector<detail::View> views;
  const std::string plane = "(" + std::string(short_name(W::names[0])) + ", " +
                            std::string(short_name(W::names[1])) + ")";
  views.push_back(
      {ax, ay, (dims == 3 ? "Top view " : "Workspace ") + plane,
       Frame{left, top, range_x * scale, range_y * scale, problem.sample_lower[ax],
             problem.sample_upper[ax], problem.sample_lower[ay], problem.sample_upper[ay]},
       W::names[0], W::names[1]});
  if constexpr (dims == 3) {
    constexpr int az = W::axes[2];
    views[0].depth = az;
    views[0].depth_lo = problem.sample_lower[az];
    views[0].depth_hi = problem.sample_upper[az];
    const double range_z = problem.sample_upper[az] - problem.sample_lower[az];
    const Frame& t = views[0].frame;
    views.push_back({ax, az,
                     "Side view (" + std::string(short_name(W::names[0])) + ", " +
                         std::string(short_name(W::names[2])) + ")",
                     Frame{left, t.top + t.height + 62, range_x * scale, range_z * scale,
                           problem.sample_lower[ax], problem.sample_upper[ax],
                           problem.sample_lower[az], problem.sample_upper[az]},
                     W::names[0], W::names[2], ay, problem.sample_lower[ay],
                     problem.sample_upper[ay]});
  }
  const Frame& last = views.back().frame;
  const double legend_left = left + views[0].frame.width + 30;
  const double legend_width = 360;

  // Trajectories: every drawn node's control, re-integrated from the start.
  const BranchIndex ix = index_branches(policy);
  std::vector<State> arrival(policy.size(), policy.start());
  std::vector<std::vector<State>> path(policy.size());  // the states a node's control passes
  for (std::size_t i = 0; i < policy.size(); ++i) {
    const auto& n = policy.node(i);
    if (!n.acts || ix.rank[i] == BranchIndex::none) continue;
    State x = arrival[i];
    path[i].reserve(n.steps + 1);
    path[i].push_back(x);
    for (std::uint32_t s = 0; s < n.steps; ++s) {
      x = dyn.step(x, n.u, policy.dt());
      path[i].push_back(x);
    }
    for (std::uint32_t c = n.first_child; c < n.first_child + n.num_children; ++c) arrival[c] = x;
  }

  // Each drawn branch's observations, as legend lines.
  std::vector<std::vector<std::string>> outcome_lines(ix.drawn);
  std::size_t outcome_line_count = 0;
  for (std::size_t b = 0; b < ix.drawn; ++b) {
    std::vector<std::string> seen;
    for (std::size_t i = ix.branches[b].leaf; i != 0; i = ix.parent[i]) {
      auto obs = observations_at(policy, model, ix, i);
      seen.insert(seen.begin(), obs.begin(), obs.end());
    }
    outcome_lines[b] =
        seen.empty() ? std::vector<std::string>{"(no observation)"} : wrap(seen, 62, 3);
    if (!W::resources.empty()) {
      std::vector<std::string> held;
      for (const Resource& r : W::resources)
        held.push_back(std::string(r.name) + " " + number(policy.start()[r.coordinate], 3) +
                       " at the start, " + number(arrival[ix.branches[b].leaf][r.coordinate], 3) +
                       " at the stop");
      for (auto& line : wrap(held, 62, 2)) outcome_lines[b].push_back(std::move(line));
    }
    outcome_line_count += outcome_lines[b].size();
  }
  // Regions that constrain no workspace axis (e.g. "fuel >= 0") are not drawn nor listed.
  const auto drawable = [&](const Region& r) {
    for (const auto& clause : r.clauses)
      for (const auto& p : clause)
        for (const auto& view : views)
          if (!std::holds_alternative<detail::Everywhere>(
                  std::visit([&](const auto& prim) { return detail::project(prim, view); }, p)))
            return true;
    return false;
  };
  std::vector<std::size_t> listed;  // the labelled regions drawn
  for (std::size_t r = 0; r < model.labeled_regions().size(); ++r)
    if (drawable(model.labeled_regions()[r].region)) listed.push_back(r);

  // The legend's height, line by line as drawn below, sizes the canvas.
  const double legend_height =
      17.0 * static_cast<double>(4 + listed.size()) + 22 + 16.0 * static_cast<double>(ix.drawn) +
      11.5 * static_cast<double>(outcome_line_count) + 4.5 * static_cast<double>(ix.drawn) +
      (ix.drawn < ix.branches.size() ? 16 : 0) + 30;
  const double height = std::max(last.top + last.height + 45, top + legend_height);
  const double width = std::max({legend_left + legend_width, text_width(info.subtitle, 11) + 30,
                                 text_width(info.title, 15) * 1.1 + 30});
  Canvas c(width, height);
  c.text(left - 40, 22, info.title, 15, "start", 0, true);
  c.text(left - 40, 40, info.subtitle, 11, "start", 0, false, "#444444");

  std::size_t clip_ids = 0;
  bool any_obstacle = false;
  for (std::size_t vi = 0; vi < views.size(); ++vi) {
    const detail::View& view = views[vi];
    const Frame& f = view.frame;
    detail::Labels labels;
    c.begin_group(vi == 0 ? "workspace-top" : "workspace-side");
    c.rect(f.left, f.top, f.width, f.height, Style{.fill = panel_background});
    detail::draw_workspace_axes(c, view);

    // Labelled regions, then observation regions over them.
    std::vector<std::pair<std::string, std::pair<double, double>>> names;
    c.begin_group(vi == 0 ? "regions-top" : "regions-side");
    const auto& labeled = model.labeled_regions();
    for (std::size_t r = 0; r < labeled.size(); ++r) {
      const std::string attrs = "fill=\"" + std::string(region_color(r)) +
                                "\" fill-opacity=\"0.6\" stroke=\"#555555\" stroke-width=\"0.8\"";
      if (auto at = detail::draw_region(c, labeled[r].region, view, attrs, clip_ids))
        names.emplace_back(labeled[r].name, *at);
    }
    for (const auto& o : model.observation_regions()) {
      const std::string attrs = "fill=\"" + std::string(observation_fill) +
                                "\" fill-opacity=\"0.35\" stroke=\"" + observation_stroke +
                                "\" stroke-width=\"1.2\" stroke-dasharray=\"5,3\"";
      if (auto at = detail::draw_region(c, o.region, view, attrs, clip_ids))
        names.emplace_back(o.name, *at);
    }
    c.end_group();

    // Hard obstacles, sampled from the free-space predicate.
    if constexpr (requires { dyn.free_space(); }) {
      const auto rects = detail::obstacle_rects(view, problem.start, dyn.free_space(), view.depth,
                                                view.depth_lo, view.depth_hi);
      c.begin_group(vi == 0 ? "obstacles-top" : "obstacles-side",
                    "fill=\"" + std::string(obstacle_color) + "\" shape-rendering=\"crispEdges\"");
      for (const auto& r : rects)
        c.raw("<rect x=\"" + number(r[0]) + "\" y=\"" + number(r[1]) + "\" width=\"" +
              number(r[2]) + "\" height=\"" + number(r[3]) + "\"/>\n");
      c.end_group();
      any_obstacle = any_obstacle || !rects.empty();
    }

    // Trajectories: less probable branches first, so that a shared stretch shows the colour
    // of the most probable branch through it.
    c.begin_group(vi == 0 ? "trajectories-top" : "trajectories-side");
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < policy.size(); ++i)
      if (!path[i].empty()) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return ix.rank[a] > ix.rank[b]; });
    for (std::size_t i : order) {
      std::vector<std::pair<double, double>> pts;
      for (const State& x : path[i]) {
        const std::pair<double, double> p{f.px(x[view.h]), f.py(x[view.v])};
        // Points closer than half a pixel to the last one add nothing but bytes.
        if (!pts.empty() &&
            std::hypot(p.first - pts.back().first, p.second - pts.back().second) < 0.5 &&
            &x != &path[i].back())
          continue;
        pts.push_back(p);
      }
      c.polyline(pts, Style{.stroke = branch_color(ix.rank[i]), .stroke_width = 2.5});
    }
    // Observation points (where the policy branches) and stops.
    for (std::size_t i = 0; i < policy.size(); ++i) {
      const auto& n = policy.node(i);
      if (ix.rank[i] == BranchIndex::none || i == 0) continue;
      const State& x = arrival[i];
      const double px = f.px(x[view.h]), py = f.py(x[view.v]);
      if (!n.acts) {
        c.circle(px, py, 4.5,
                 Style{.fill = branch_color(ix.rank[i]), .stroke = "white", .stroke_width = 1.2});
        labels.block(px, py, 4.5);
      } else if (n.observed) {  // siblings share the point: drawn once per drawn outcome
        c.path(diamond(px, py, 6),
               Style{.fill = "white", .stroke = "#222222", .stroke_width = 1.5});
        labels.block(px, py, 6);
      }
    }
    c.end_group();
    const State& x0 = policy.start();
    c.circle(f.px(x0[view.h]), f.py(x0[view.v]), 6,
             Style{.fill = start_color, .stroke = "black", .stroke_width = 1});
    labels.block(f.px(x0[view.h]), f.py(x0[view.v]), 6);

    for (const auto& [name, at] : names)
      if (auto p = labels.place(name, at.first, at.second + 3))
        c.text(p->first, p->second, name, 9.5, "middle", 0, false, "#222222");
    c.rect(f.left, f.top, f.width, f.height, Style{.stroke = "#333333", .stroke_width = 1.2});
    c.end_group();
  }

  // Legend.
  c.begin_group("legend");
  double y = top + 4;
  const double lx = legend_left;
  const auto swatch_line = [&](std::string_view text) {
    c.text(lx + 22, y + 4, text, 11, "start");
    y += 17;
  };
  c.circle(lx + 8, y, 5, Style{.fill = start_color, .stroke = "black"});
  swatch_line("start");
  if (any_obstacle) {
    c.rect(lx, y - 6, 16, 12, Style{.fill = obstacle_color});
    swatch_line("obstacle (hard: invalid states)");
  }
  for (std::size_t r : listed) {
    c.rect(
        lx, y - 6, 16, 12,
        Style{.fill = region_color(r), .stroke = "#555555", .stroke_width = 0.8, .opacity = 0.6});
    swatch_line("labelled region " + model.labeled_regions()[r].name);
  }
  if (!model.observation_regions().empty()) {
    c.rect(lx, y - 6, 16, 12,
           Style{.fill = observation_fill,
                 .stroke = observation_stroke,
                 .stroke_width = 1.2,
                 .opacity = 0.35,
                 .dash = "4,2"});
    swatch_line("observation region (first entry observes)");
  }
  c.path(diamond(lx + 8, y, 6), Style{.fill = "white", .stroke = "#222222", .stroke_width = 1.5});
  swatch_line("observation taken: the policy branches");
  y += 6;
  c.text(lx, y, "Branches: P = probability, S = P(task | branch)", 11, "start", 0, true);
  y += 16;
  for (std::size_t b = 0; b < ix.drawn; ++b) {
    const Branch& br = ix.branches[b];
    c.line(lx, y - 4, lx + 16, y - 4, branch_color(b), 3.5);
    c.text(lx + 22, y, "P = " + number(br.probability, 3) + ",  S = " + number(br.success, 3), 11,
           "start");
    y += 13;
    for (const std::string& line : outcome_lines[b]) {
      c.text(lx + 22, y, line, 9.5, "start", 0, false, "#444444");
      y += 11.5;
    }
    y += 4.5;
  }
  if (ix.drawn < ix.branches.size()) {
    c.text(lx, y,
           std::to_string(ix.drawn) + " of " + std::to_string(ix.branches.size()) +
               " branches drawn; the other " + std::to_string(ix.branches.size() - ix.drawn) +
               " have total P " + number(ix.hidden_probability, 3),
           10.5, "start", 0, true, "#aa0000");
    y += 16;
  }
  c.text(lx, y + 6, "value = sum of P x S = " + number(policy.value(), 4), 11, "start", 0, true);
  c.end_group();
  return c.str();
}

/// \brief The policy tree: node 0, every observed node and every stop, joined by the runs of
/// controls between them; each box shows the belief over the environment states and the
/// node's value (its subtree's exact success probability), each edge the outcome observed,
/// its probability and the controls held. Branches have the colours of `policy_svg`; only the
/// drawn branches' nodes appear.
template <DrawableDynamics D, class M>
std::string policy_tree_svg(const Problem<D, M>& problem,
                            const Policy<typename D::State, typename D::Control>& policy,
                            const PictureInfo& info) {
  using W = Workspace<D>;
  const auto& model = problem.model;
  const auto& env = model.environment();
  const BranchIndex ix = index_branches(policy);
  const std::size_t n = policy.size();
  if (n == 0) {
    Canvas c(400, 80);
    c.text(200, 40, "empty policy", 14);
    return c.str();
  }

  // The shown nodes and, for each, its shown parent and the controls in between.
  std::vector<bool> shown(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& node = policy.node(i);
    if (ix.rank[i] == BranchIndex::none) continue;
    shown[i] = i == 0 || !node.acts || node.observed || policy.node(ix.parent[i]).num_children > 1;
  }
  std::vector<std::size_t> up(n, 0);          // nearest shown ancestor
  std::vector<std::uint32_t> controls(n, 0);  // controls from `up` to here
  std::vector<double> seconds(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t p = ix.parent[i];
    const bool p_shown = shown[p];
    up[i] = p_shown ? p : up[p];
    controls[i] = (p_shown ? 0 : controls[p]) + 1;
    seconds[i] = (p_shown ? 0.0 : seconds[p]) + policy.node(p).steps * policy.dt();
  }
  std::vector<std::vector<std::size_t>> kids(n);
  std::vector<std::size_t> hidden_kids(n, 0);
  std::vector<double> hidden_mass(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    if (shown[i]) kids[up[i]].push_back(i);
  }
  // Children of a shown branching node that lead to no drawn branch.
  for (std::size_t i = 0; i < n; ++i) {
    if (!shown[i]) continue;
    // Walk down the single-child chain below i to the node whose children are the outcomes.
    std::size_t j = i;
    while (policy.node(j).acts && policy.node(j).num_children == 1) {
      const std::size_t next = policy.node(j).first_child;
      if (shown[next]) break;
      j = next;
    }
    const auto& nj = policy.node(j);
    if (!nj.acts || nj.num_children <= 1) continue;
    for (std::uint32_t ch = nj.first_child; ch < nj.first_child + nj.num_children; ++ch)
      if (ix.rank[ch] == BranchIndex::none) {
        ++hidden_kids[i];
        hidden_mass[i] += policy.node(ch).probability;
      }
  }

  // The resources at each node: its state, re-integrated from the start.
  std::vector<typename D::State> state(W::resources.empty() ? 0 : n, policy.start());
  for (std::size_t i = 0; i < state.size(); ++i) {
    const auto& node = policy.node(i);
    if (!node.acts) continue;
    auto x = state[i];
    for (std::uint32_t s = 0; s < node.steps; ++s)
      x = problem.dynamics.step(x, node.u, policy.dt());
    for (std::uint32_t ch = node.first_child; ch < node.first_child + node.num_children; ++ch)
      state[ch] = x;
  }

  // Tidy layout: leaves left to right in depth-first order, a parent over its children.
  constexpr double box_w = 170, gap_x = 16, level_h = 160;
  const double box_h = W::resources.empty() ? 70 : 82;
  std::vector<double> cx(n, 0.0), cy(n, 0.0);
  double next_x = 0;
  std::size_t depth_max = 0;
  const auto layout = [&](const auto& self, std::size_t i, std::size_t depth) -> void {
    cy[i] = static_cast<double>(depth);
    depth_max = std::max(depth_max, depth);
    if (kids[i].empty()) {
      cx[i] = next_x;
      next_x += box_w + gap_x;
      return;
    }
    for (std::size_t k : kids[i]) self(self, k, depth + 1);
    cx[i] = 0.5 * (cx[kids[i].front()] + cx[kids[i].back()]);
  };
  layout(layout, 0, 0);
  const double margin = 20, top = 70;
  const std::string caption =
      "Boxes: node, V = success probability of its subtree, belief P(e); edges: outcome, "
      "its probability, the controls held";
  // The last column's edge labels reach past its boxes; a small tree still shows the captions.
  const double width = std::max(
      {next_x - gap_x + 2 * margin + 90, 520.0, text_width(info.subtitle, 11) + 2 * margin,
       text_width(info.title, 15) * 1.1 + 2 * margin, text_width(caption, 10) + 2 * margin});
  const double height = top + static_cast<double>(depth_max) * level_h + box_h + 60;
  Canvas c(width, height);
  c.text(margin, 22, info.title, 15, "start", 0, true);
  c.text(margin, 40, info.subtitle, 11, "start", 0, false, "#444444");
  c.text(margin, 56, caption, 10, "start", 0, false, "#444444");
  const auto X = [&](std::size_t i) { return margin + cx[i] + box_w / 2; };
  const auto Y = [&](std::size_t i) { return top + cy[i] * level_h; };

  c.begin_group("tree");
  // Edges first, under the boxes.
  for (std::size_t i = 1; i < n; ++i) {
    if (!shown[i]) continue;
    const std::size_t p = up[i];
    // Down from the parent, across to the child's column in the upper part of the gap, then
    // straight down: the lower part of the gap, right of the child's edge, holds its label.
    const double x0 = X(p), y0 = Y(p) + box_h, x1 = X(i), y1 = Y(i);
    c.path("M " + number(x0) + " " + number(y0) + " L " + number(x0) + " " + number(y0 + 8) +
               " C " + number(x0) + " " + number(y0 + 30) + " " + number(x1) + " " +
               number(y0 + 12) + " " + number(x1) + " " + number(y0 + 34) + " L " + number(x1) +
               " " + number(y1),
           Style{.stroke = branch_color(ix.rank[i]), .stroke_width = 2.5});
    const auto lines = wrap(observations_at(policy, model, ix, i), 30, 2);
    const double lx = x1 + 6;
    double ty = y1 - 8 - 12.0 * static_cast<double>(lines.size());
    for (const auto& line : lines) {
      c.text(lx, ty, line, 9.5, "start", 0, true, branch_color(ix.rank[i]));
      ty += 12;
    }
    const bool outcome = policy.node(ix.parent[i]).num_children > 1 || policy.node(i).observed;
    c.text(lx, ty,
           (outcome ? "P = " + number(policy.node(i).probability, 3) + ", " : std::string()) +
               std::to_string(controls[i]) + (controls[i] == 1 ? " control, " : " controls, ") +
               number(seconds[i], 2) + " s",
           9, "start", 0, false, "#555555");
  }
  // Boxes.
  for (std::size_t i = 0; i < n; ++i) {
    if (!shown[i]) continue;
    const auto& node = policy.node(i);
    const double x = X(i) - box_w / 2, y = Y(i);
    const bool stop = !node.acts;
    c.rect(x, y, box_w, box_h,
           Style{.fill = stop ? "#f3f7ff" : "white",
                 .stroke = branch_color(ix.rank[i]),
                 .stroke_width = stop ? 2.5 : 1.5});
    c.text(x + 6, y + 14,
           (i == 0 ? std::string("start")
            : stop ? std::string("stop")
                   : std::string("node")) +
               " " + std::to_string(i),
           10.5, "start", 0, true);
    c.text(x + box_w - 6, y + 14, "V " + number(policy.value_of(i), 3), 10.5, "end", 0, true);
    // The belief over e, most likely first, at most three entries.
    std::vector<std::pair<double, std::string>> b;
    for (const BeliefEntry& e : policy.belief(i))
      b.emplace_back(e.p, e.env < env.size() ? env.name(e.env) : "?");
    std::stable_sort(b.begin(), b.end(),
                     [](const auto& l, const auto& r) { return l.first > r.first; });
    for (std::size_t k = 0; k < std::min<std::size_t>(b.size(), 2); ++k) {
      const double ty = y + 28 + 11 * static_cast<double>(k);
      c.text(x + 6, ty, clip_text(b[k].second, 27), 9, "start");
      c.text(x + box_w - 6, ty, number(b[k].first, 3), 9, "end");
    }
    if (b.size() > 2)
      c.text(x + 6, y + 50,
             "+" + std::to_string(b.size() - 2) + " more environment state" +
                 (b.size() > 3 ? "s" : ""),
             9, "start", 0, false, "#666666");
    c.text(x + 6, y + 64,
           "accepted " + number(node.accepted, 3) + ", trapped " + number(node.trapped, 3), 9,
           "start", 0, false, "#444444");
    if (!state.empty()) {
      std::string held;
      for (const Resource& r : W::resources)
        held += (held.empty() ? "" : ", ") + std::string(r.name) + " " +
                number(state[i][r.coordinate], 3);
      c.text(x + 6, y + 76, clip_text(held, 30), 9, "start", 0, false, "#444444");
    }
    if (hidden_kids[i] > 0)
      c.text(X(i) - 8, y + box_h + 12,
             "+" + std::to_string(hidden_kids[i]) + " outcomes not drawn (P " +
                 number(hidden_mass[i], 3) + ")",
             9, "end", 0, false, "#aa0000");
  }
  c.end_group();
  if (ix.drawn < ix.branches.size())
    c.text(width - margin, 22,
           std::to_string(ix.drawn) + " of " + std::to_string(ix.branches.size()) +
               " branches drawn (the others: total P " + number(ix.hidden_probability, 3) + ")",
           11, "end", 0, true, "#aa0000");
  return c.str();
}

}  // namespace sabpi::viz
