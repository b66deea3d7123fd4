// SPDX-License-Identifier: MIT
// JsonWriter and write_policy_json (include/sabpi/io/), read back by an independent parser
// (nlohmann::json). They live with the CLI tests because the CLI is their first user.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/io/json_writer.hpp>
#include <sabpi/io/policy_json.hpp>
#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/random/rng.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

TEST_SUITE("cli") {
  TEST_CASE("json writer: strings are escaped so that a parser reads them back") {
    std::string all;  // every ASCII byte, some UTF-8, an embedded NUL
    for (int c = 1; c < 0x80; ++c) all += static_cast<char>(c);
    all += "\xC3\xA9 \xE2\x88\x80 \xF0\x9F\x98\x80";  // e-acute, for-all, an emoji: UTF-8
    all += '\0';
    all += "end";
    std::ostringstream out;
    sabpi::JsonWriter w(out);
    w.begin_object().member("s", all).member("\"k\\", "v").end_object();
    const auto j = nlohmann::json::parse(out.str());
    CHECK(j["s"].get<std::string>() == all);
    CHECK(j["\"k\\"] == "v");
    CHECK(sabpi::JsonWriter::quote("a\"b\\c\n\x01") == "\"a\\\"b\\\\c\\n\\u0001\"");
  }

  TEST_CASE("json writer: doubles round-trip with 17 digits, non-finite as null") {
    sabpi::Rng rng(3);
    std::ostringstream out;
    sabpi::JsonWriter w(out);
    std::vector<double> xs{0.0,
                           -0.0,
                           1.0,
                           0.1,
                           1.0 / 3,
                           -2.5e-308,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest()};
    for (int i = 0; i < 2000; ++i) {
      const std::uint64_t bits = rng();
      double x;
      std::memcpy(&x, &bits, sizeof x);
      if (std::isfinite(x)) xs.push_back(x);
    }
    w.begin_array();
    for (double x : xs) w.value(x);
    w.value(std::nan("")).value(std::numeric_limits<double>::infinity());
    w.value(-std::numeric_limits<double>::infinity());
    w.end_array();
    CHECK(w.complete());
    const auto j = nlohmann::json::parse(out.str());
    REQUIRE(j.size() == xs.size() + 3);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      CAPTURE(i);
      CHECK(j[i].get<double>() == xs[i]);  // bit-exact (and -0 == 0)
    }
    CHECK(j[xs.size()].is_null());
    CHECK(j[xs.size() + 1].is_null());
    CHECK(j[xs.size() + 2].is_null());
    CHECK(sabpi::JsonWriter::format_double(0.1) == "0.10000000000000001");
    CHECK(sabpi::JsonWriter::format_double(1.0) == "1");
    CHECK(sabpi::JsonWriter::format_double(1e300) == "1.0000000000000001e+300");
  }

  TEST_CASE("json writer: nesting, integers, indentation, misuse") {
    for (int indent : {0, 2}) {
      std::ostringstream out;
      sabpi::JsonWriter w(out, indent);
      w.begin_object();
      w.key("empty_object").begin_object().end_object();
      w.key("empty_array").begin_array().end_array();
      w.member("u64", std::numeric_limits<std::uint64_t>::max());
      w.member("i64", std::numeric_limits<std::int64_t>::min());
      w.member("yes", true).member("nothing", nullptr);
      w.key("nested").begin_array().begin_array().value(1).end_array().begin_object();
      w.member("a", "b").end_object().end_array();
      w.end_object();
      CAPTURE(out.str());
      const auto j = nlohmann::json::parse(out.str());
      CHECK(j == nlohmann::json::parse(R"({"empty_object": {}, "empty_array": [],
        "u64": 18446744073709551615, "i64": -9223372036854775808, "yes": true,
        "nothing": null, "nested": [[1], {"a": "b"}]})"));
      CHECK((out.str().find('\n') != std::string::npos) == (indent > 0));
    }
    std::ostringstream out;
    sabpi::JsonWriter w(out);
    w.begin_object();
    CHECK_THROWS_AS(w.value(1), std::logic_error);  // a member needs a key
    CHECK_THROWS_AS(w.end_array(), std::logic_error);
    w.key("k");
    CHECK_THROWS_AS(w.key("again"), std::logic_error);
    CHECK_THROWS_AS(w.end_object(), std::logic_error);  // the key awaits its value
    w.value(2).end_object();
    CHECK_THROWS_AS(w.value(3), std::logic_error);  // one top-level value
    CHECK(out.str() == R"({"k":2})");
  }

  TEST_CASE("policy json: a hand-built door-key policy, every field") {
    const auto problem = sabpi::door_key(sabpi::ExplicitDfa::from_ltlf(sabpi::door_key_task));
    // Root acts; its action observes key region 1 (memory bit 1): "not correct" with
    // probability 2/3 stops with accepted mass 1/4, "correct" with 1/3 stops accepted.
    // Value = 2/3 * 1/4 + 1/3 * 1 = 1/2.
    sabpi::Policy<Eigen::Vector2d, Eigen::Vector2d> policy(Eigen::Vector2d(1, 1), 0.05);
    auto& nodes = policy.nodes();
    auto& beliefs = policy.beliefs();
    using Node = sabpi::Policy<Eigen::Vector2d, Eigen::Vector2d>::Node;
    Node root;
    root.x = Eigen::Vector2d(1, 1);
    root.acts = true;
    root.u = Eigen::Vector2d(0.5, -1);
    root.steps = 7;
    root.first_child = 1;
    root.num_children = 2;
    root.belief_offset = 0;
    root.belief_count = 3;
    for (std::uint32_t e = 0; e < 3; ++e) beliefs.push_back({e, 0, 1.0 / 3});
    Node miss;
    miss.x = Eigen::Vector2d(std::nan(""), 2);
    miss.u = Eigen::Vector2d::Zero();
    miss.probability = 2.0 / 3;
    miss.accepted = 0.25;
    miss.trapped = 0.5;
    miss.memory = 0b010;
    miss.observed = true;
    miss.outcome = 0;
    miss.belief_offset = 3;
    miss.belief_count = 2;
    beliefs.push_back({0, 0, 0.5});
    beliefs.push_back({2, 3, 0.5});
    Node hit = miss;
    hit.x = Eigen::Vector2d(4, 8.5);
    hit.probability = 1.0 / 3;
    hit.accepted = 1;
    hit.trapped = 0;
    hit.outcome = 1;
    hit.belief_offset = 5;
    hit.belief_count = 1;
    beliefs.push_back({1, 2, 1.0});
    nodes = {root, miss, hit};
    REQUIRE(policy.value() == doctest::Approx(0.5));

    std::ostringstream out;
    sabpi::write_policy_json(out, policy, problem.model);
    const auto j = nlohmann::json::parse(out.str());
    const auto expected = nlohmann::json::parse(R"({
      "format": "sabpi-policy", "version": 1, "value": 0.5, "dt": 0.05, "start": [1, 1],
      "environment": {"states": ["key0", "key1", "key2"],
                      "prior": [0.3333333333333333, 0.3333333333333333, 0.3333333333333333]},
      "observation_regions": [{"name": "key0", "outcomes": ["!correctkey", "correctkey"]},
                              {"name": "key1", "outcomes": ["!correctkey", "correctkey"]},
                              {"name": "key2", "outcomes": ["!correctkey", "correctkey"]}],
      "nodes": [
        {"id": 0, "value": 0.5, "probability": 1, "accepted": 0, "trapped": 0, "memory": [],
         "observed": false, "outcome": 0, "observations": [],
         "belief": [{"env": "key0", "q": 0, "p": 0.3333333333333333},
                    {"env": "key1", "q": 0, "p": 0.3333333333333333},
                    {"env": "key2", "q": 0, "p": 0.3333333333333333}],
         "x": [1, 1], "action": {"u": [0.5, -1], "steps": 7, "duration": 0.35000000000000003},
         "children": [1, 2]},
        {"id": 1, "value": 0.25, "probability": 0.6666666666666666, "accepted": 0.25,
         "trapped": 0.5, "memory": ["key1"], "observed": true, "outcome": 0,
         "observations": [{"region": "key1", "outcome": "!correctkey"}],
         "belief": [{"env": "key0", "q": 0, "p": 0.5}, {"env": "key2", "q": 3, "p": 0.5}],
         "x": [null, 2], "action": null, "children": []},
        {"id": 2, "value": 1, "probability": 0.3333333333333333, "accepted": 1, "trapped": 0,
         "memory": ["key1"], "observed": true, "outcome": 1,
         "observations": [{"region": "key1", "outcome": "correctkey"}],
         "belief": [{"env": "key1", "q": 2, "p": 1}],
         "x": [4, 8.5], "action": null, "children": []}]})");
    CHECK(j == expected);
    if (j != expected) MESSAGE(j.dump(2));
    CHECK(j["nodes"][0]["action"]["duration"].get<double>() == 7 * 0.05);

    // Pretty-printed, the same document.
    std::ostringstream pretty;
    sabpi::write_policy_json(pretty, policy, problem.model, 2);
    CHECK(nlohmann::json::parse(pretty.str()) == j);

    // A memory bit the model does not name is an inconsistency, not silently dropped.
    nodes[1].memory = std::uint64_t{1} << 40;
    std::ostringstream bad;
    CHECK_THROWS_AS(sabpi::write_policy_json(bad, policy, problem.model), std::logic_error);
  }
}
