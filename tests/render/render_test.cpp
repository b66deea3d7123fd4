// SPDX-License-Identifier: MIT
// The pictures of `sabpi plan --svg` and `--svg-tree` (include/sabpi/viz/policy_svg.hpp), rendered
// with rsvg-convert and decoded: for each environment the picture must not be blank, must be
// of bounded size and must show the obstacle colour and, where the policy branches, at least
// two branch colours. rsvg-convert's --export-id renders the workspace panels alone, so the
// legend's swatches (which carry the same colours) cannot make a check pass. The colours are
// viz/policy_svg.hpp's constants; the number of branches comes from the policy's JSON file.
//
// rsvg-convert is found by CMake (SABPI_RSVG_CONVERT) and zlib decodes the PNGs
// (SABPI_HAVE_ZLIB); a missing one fails these tests and says to run scripts/install-deps.sh.
#include <doctest/doctest.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <sabpi/benchmarks/fork.hpp>

#include <sabpi/viz/policy_svg.hpp>
#include "cli/sabpi_process.hpp"
#include "package/drawn_problem.hpp"
#if SABPI_HAVE_ZLIB
#include "render/png.hpp"
#endif

namespace {

namespace fs = std::filesystem;
using namespace sabpi::test;  // NOLINT: a test file
namespace svg = sabpi::viz;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Whether the tools these tests need are here; a missing one is a failure, not a skip.
bool have_renderer() {
  const std::string rsvg = SABPI_RSVG_CONVERT;
  const bool found = !rsvg.empty() && fs::exists(rsvg);
  CHECK_MESSAGE(found, "rsvg-convert not found: run scripts/install-deps.sh (librsvg2-bin)");
  CHECK_MESSAGE(SABPI_HAVE_ZLIB, "zlib not found: run scripts/install-deps.sh (zlib1g-dev)");
  return found && SABPI_HAVE_ZLIB;
}

#if SABPI_HAVE_ZLIB
// `svg_file` (or only its element `id`) rendered by rsvg-convert and decoded.
Image render(const fs::path& svg_file, const std::string& id = {}) {
  const fs::path png = svg_file.string() + (id.empty() ? "" : "." + id) + ".png";
  std::string command = shell_quote(SABPI_RSVG_CONVERT) + " ";
  if (!id.empty()) command += "--export-id=" + shell_quote(id) + " ";
  command += shell_quote(svg_file.string()) + " -o " + shell_quote(png.string()) + " 2>&1";
  INFO("command: ", command);
  REQUIRE(std::system(command.c_str()) == 0);
  return read_png(png.string());
}

// The number of branch colours drawn with at least `min_pixels` pixels in `img`.
std::size_t branch_colours(const Image& img, std::size_t branches, std::size_t min_pixels) {
  std::size_t seen = 0;
  for (std::size_t b = 0; b < branches && b < svg::max_branches; ++b) {
    const std::size_t n = img.count(svg::branch_color(b));
    MESSAGE("branch ", b, " (", std::string(svg::branch_color(b)), "): ", n, " pixels");
    seen += n >= min_pixels;
  }
  return seen;
}

struct Expect {
  const char* env;
  const char* args;  // iterations and, for Fire Detection, a prior with a branching optimum
  bool obstacles;
  bool three_d;
};

void check_environment(const Expect& e) {
  if (!have_cli() || !have_renderer()) return;
  const std::string stem = std::string("render_") + e.env;
  const fs::path a = scratch(stem + ".svg"), b = scratch(stem + "_tree.svg");
  const fs::path policy_file = scratch(stem + ".json");
  const Run r =
      run("plan --env " + std::string(e.env) + " --seed 1 " + e.args + " --svg " +
          shell_quote(a.string()) + " --svg-tree " + shell_quote(b.string()) + " --policy-json " +
          shell_quote(policy_file.string()) + " --quiet --report json 2>&1");
  INFO("output: ", r.out);
  REQUIRE(r.status == 0);

  // The branches: one per stop of the policy.
  const auto policy = nlohmann::json::parse(slurp(policy_file));
  std::size_t stops = 0;
  for (const auto& node : policy["nodes"]) stops += node["action"].is_null();
  const bool branches = stops >= 2;
  MESSAGE(std::string(e.env), ": ", stops, " branches");

  // Bounded, not blank.
  CHECK(fs::file_size(a) < 300'000);
  CHECK(fs::file_size(b) < 300'000);
  const Image whole = render(a);
  CHECK(whole.width >= 600);
  CHECK(whole.width <= 2000);
  CHECK(whole.height <= 2000);
  CHECK(whole.non_white() > whole.pixels.size() / 10);

  // The workspace panels alone: obstacles and the trajectories' colours.
  for (const char* view : {"workspace-top", "workspace-side"}) {
    if (!e.three_d && std::string(view) == "workspace-side") continue;
    INFO("view: ", std::string(view));
    const Image panel = render(a, view);
    // The panel's background (at least 440 x 176 px, the side view) shows, largely uncovered.
    CHECK(panel.count(svg::panel_background, 1) > 30'000);
    if (e.obstacles) CHECK(panel.count(svg::obstacle_color) > 500);
    CHECK(panel.count(svg::start_color) > 30);
    // The most probable branch's colour always shows (it is drawn over shared stretches); a
    // branching policy shows at least a second one.
    CHECK(panel.count(svg::branch_color(0)) > 150);
    CHECK(branch_colours(panel, stops, 20) >= (branches ? 2U : 1U));
  }

  // The tree: not blank, its edges in the branch colours.
  const Image tree = render(b);
  CHECK(tree.non_white() > 2000);
  CHECK(tree.width <= 3000);
  CHECK(branch_colours(tree, stops, 40) >= (branches ? 2U : 1U));
}
#endif

}  // namespace

TEST_SUITE("render") {
#if SABPI_HAVE_ZLIB
  TEST_CASE("plan --svg/--svg-tree door-key: walls, three branches") {
    check_environment({"door-key", "--iterations 200", true, false});
  }
  TEST_CASE("plan --svg/--svg-tree fork: walls, two branches") {
    check_environment({"fork", "--iterations 200", true, false});
  }
  TEST_CASE("plan --svg/--svg-tree rock-sample: no obstacles, branches") {
    check_environment({"rock-sample", "--iterations 200", false, false});
  }
  TEST_CASE("plan --svg/--svg-tree fire-detection: top and side view, trees, branches") {
    // The paper's prior makes "go to exit A" optimal without looking (0.989); prior seed 2
    // gives a policy that observes and branches within 300 iterations.
    check_environment({"fire-detection", "--iterations 300 --prior-seed 2", true, true});
  }
  TEST_CASE(
      "a consumer's own problem (tests/package/drawn_problem.hpp): its regions, obstacle, "
      "battery, branches") {
    if (!have_renderer()) return;
    const consumer::Drawn drawn = consumer::draw_labs();
    CHECK(drawn.value == doctest::Approx(0.9));  // the beacon's accuracy
    const fs::path a = scratch("render_consumer.svg"), b = scratch("render_consumer_tree.svg");
    std::ofstream(a) << drawn.workspace;
    std::ofstream(b) << drawn.tree;
    const Image panel = render(a, "workspace-top");
    CHECK(panel.count(svg::panel_background, 1) > 30'000);
    // The block [3.5, 4.5] x [1.5, 2.5] at 44 px per metre: about 44 x 44 px of obstacle.
    CHECK(panel.count(svg::obstacle_color) > 1500);
    CHECK(panel.count(svg::obstacle_color) < 2500);
    CHECK(panel.count(svg::start_color) > 30);
    // The beacon says which lab is open: two branches, both drawn.
    CHECK(branch_colours(panel, 2, 150) == 2);
    // The battery is printed: at the start, and at each of the two stops.
    CHECK(drawn.workspace.find("battery 1 at the start") != std::string::npos);
    const Image tree = render(b);
    CHECK(tree.non_white() > 2000);
    CHECK(branch_colours(tree, 2, 40) == 2);
    // The caption of this small tree is not clipped: the picture is wider than its text.
    CHECK(tree.width >= 600);
  }
#else
  TEST_CASE("plan --svg renders") {
    have_renderer();
  }
#endif

  TEST_CASE("names keep off the markers: a name over a stop's dot moves down a line") {
    // A name is 11 px tall from its baseline up; a dot of radius 4.5 at (100, 100) blocks
    // baselines within 11 px of 103. The first free baseline below is 103 + 11 = 114.
    svg::detail::Labels labels;
    labels.block(100, 100, 4.5);
    const auto at = labels.place("rock0", 100, 103);
    REQUIRE(at.has_value());
    CHECK(at->first == doctest::Approx(100));
    CHECK(at->second == doctest::Approx(114));
    // Far from the dot, a name stays where it was asked to go.
    const auto far = labels.place("rock1", 300, 103);
    REQUIRE(far.has_value());
    CHECK(far->second == doctest::Approx(103));
  }

  TEST_CASE("branches: probabilities multiply along the path, most probable first") {
    // Root acts; outcome a (0.3) stops with 0.5 accepted; outcome b (0.7) acts once more and
    // stops with 1: branches b (0.7, S 1) then a (0.3, S 0.5), value 0.3 * 0.5 + 0.7 = 0.85.
    sabpi::Policy<Eigen::Vector2d, Eigen::Vector2d> p(Eigen::Vector2d(0, 0), 0.1);
    using Node = sabpi::Policy<Eigen::Vector2d, Eigen::Vector2d>::Node;
    Node root{}, a{}, b{}, b2{};
    for (Node* node : {&root, &a, &b, &b2}) node->x = node->u = Eigen::Vector2d::Zero();
    root.acts = true, root.steps = 1, root.first_child = 1, root.num_children = 2;
    a.probability = 0.3, a.accepted = 0.5, a.observed = true;
    b.probability = 0.7, b.observed = true, b.outcome = 1;
    b.acts = true, b.steps = 1, b.first_child = 3, b.num_children = 1;
    b2.accepted = 1;
    p.nodes() = {root, a, b, b2};
    const auto ix = svg::index_branches(p);
    REQUIRE(ix.branches.size() == 2);
    CHECK(ix.branches[0].leaf == 3);
    CHECK(ix.branches[0].probability == doctest::Approx(0.7));
    CHECK(ix.branches[1].leaf == 1);
    CHECK(ix.branches[1].success == doctest::Approx(0.5));
    double value = 0;
    for (const auto& br : ix.branches) value += br.probability * br.success;
    CHECK(value == doctest::Approx(p.value()));
    CHECK(value == doctest::Approx(0.85));
    CHECK(ix.rank == std::vector<std::size_t>{0, 1, 0, 0});

    const auto capped = svg::index_branches(p, 1);
    CHECK(capped.drawn == 1);
    CHECK(capped.hidden_probability == doctest::Approx(0.3));
    CHECK(capped.rank[1] == svg::BranchIndex::none);
  }

  TEST_CASE("a policy with more branches than drawn: bounded pictures that say so") {
    // Fork, and a hand-made policy: one control, then 40 observed outcomes, each a stop.
    const auto problem = sabpi::fork();
    using P = decltype(problem);
    sabpi::Policy<P::State, P::Control> policy(problem.start, 0.05);
    using Node = decltype(policy)::Node;
    constexpr std::uint32_t n = 40;
    Node root{};
    root.x = problem.start;
    root.acts = true;
    root.u = P::Control(0.5, 0.0);
    root.steps = 20;
    root.first_child = 1;
    root.num_children = n;
    policy.nodes().push_back(root);
    for (std::uint32_t k = 0; k < n; ++k) {
      Node leaf{};
      leaf.x = problem.start;
      leaf.u = P::Control::Zero();
      leaf.probability = 1.0 / n;
      leaf.accepted = (k % 2 == 0) ? 1.0 : 0.0;
      leaf.observed = true;
      leaf.outcome = k % 2;
      leaf.memory = 1;
      policy.nodes().push_back(leaf);
    }
    const svg::PictureInfo info{"fork: hand-made", "40 outcomes"};
    const std::string picture = svg::policy_svg(problem, policy, info);
    const std::string tree = svg::policy_tree_svg(problem, policy, info);
    const std::string note = std::to_string(svg::max_branches) + " of 40 branches drawn";
    CHECK(picture.find(note) != std::string::npos);
    CHECK(tree.find(note) != std::string::npos);
    CHECK(tree.find("+28 outcomes not drawn (P 0.7)") != std::string::npos);
    CHECK(picture.size() < 100'000);
    CHECK(tree.size() < 100'000);
    // At most max_branches stop markers in the tree: one box per drawn stop.
    std::size_t stops = 0;
    for (std::size_t at = 0; (at = tree.find(">stop ", at)) != std::string::npos; ++at) ++stops;
    CHECK(stops == svg::max_branches);
  }
}
