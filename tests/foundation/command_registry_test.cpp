// SPDX-License-Identifier: MIT
// The exit-status contract of the sabpi tool's command registry (tools/sabpi).
#include <doctest/doctest.h>

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"

namespace {

struct Outcome {
  int status;
  std::string out;
  std::string err;
};

Outcome run(const sabpi::cli::Registry& registry, std::vector<const char*> args) {
  args.insert(args.begin(), "sabpi");
  std::ostringstream out;
  std::ostringstream err;
  const int status = registry.run(static_cast<int>(args.size()), args.data(), "9.8.7", out, err);
  return {status, out.str(), err.str()};
}

// A registry with one command, "echo N", that returns N, or throws on N < 0.
sabpi::cli::Registry echo_registry() {
  sabpi::cli::Registry registry;
  registry.add("echo", [](CLI::App& parent) -> sabpi::cli::Run {
    auto* cmd = parent.add_subcommand("echo", "Exit with the given status");
    auto status = std::make_shared<int>(0);
    cmd->add_option("status", *status)->required();
    return [status] {
      if (*status == -1) throw sabpi::cli::UsageError("status must not be negative");
      if (*status == -2) throw std::runtime_error("disk on fire");
      return *status;
    };
  });
  return registry;
}

}  // namespace

TEST_SUITE("foundation") {
  TEST_CASE("--version prints the program name and version, status 0") {
    const auto r = run(sabpi::cli::Registry{}, {"--version"});
    CHECK(r.status == 0);
    CHECK(r.out == "sabpi 9.8.7\n");
    CHECK(r.err.empty());
  }

  TEST_CASE("a command's returned status is the program's") {
    const auto registry = echo_registry();
    CHECK(run(registry, {"echo", "0"}).status == 0);
    CHECK(run(registry, {"echo", "1"}).status == 1);
  }

  TEST_CASE("parse errors give status 2 and point at the command's help") {
    const auto registry = echo_registry();
    SUBCASE("missing argument of a command") {
      const auto r = run(registry, {"echo"});
      CHECK(r.status == sabpi::cli::exit_usage);
      CHECK(r.err.find("run 'sabpi echo --help'") != std::string::npos);
    }
    SUBCASE("unknown option at the top level") {
      const auto r = run(registry, {"--frobnicate"});
      CHECK(r.status == sabpi::cli::exit_usage);
      CHECK(r.err.find("run 'sabpi --help'") != std::string::npos);
    }
    SUBCASE("no command given") {
      const auto r = run(registry, {});
      CHECK(r.status == sabpi::cli::exit_usage);
    }
    SUBCASE("a value that does not convert") {
      CHECK(run(registry, {"echo", "three"}).status == sabpi::cli::exit_usage);
    }
  }

  TEST_CASE("UsageError gives status 2 with its message, other exceptions give 1") {
    const auto registry = echo_registry();
    const auto usage = run(registry, {"echo", "-1"});
    CHECK(usage.status == 2);
    CHECK(usage.err == "sabpi echo: status must not be negative\nrun 'sabpi echo --help'\n");
    const auto failure = run(registry, {"echo", "-2"});
    CHECK(failure.status == 1);
    CHECK(failure.err == "sabpi echo: error: disk on fire\n");
  }

  TEST_CASE("help lists the registered commands, status 0") {
    const auto r = run(echo_registry(), {"--help"});
    CHECK(r.status == 0);
    CHECK(r.out.find("echo") != std::string::npos);
    CHECK(r.out.find("--version") != std::string::npos);
  }

  TEST_CASE("a setup returning void uses CLI11's callback and succeeds") {
    sabpi::cli::Registry registry;
    auto ran = std::make_shared<bool>(false);
    registry.add("ping", [ran](CLI::App& parent) {
      parent.add_subcommand("ping", "Do nothing")->callback([ran] { *ran = true; });
    });
    CHECK(run(registry, {"ping"}).status == 0);
    CHECK(*ran);
  }

  TEST_CASE("a setup that adds no subcommand of its name is a failure, not a crash") {
    sabpi::cli::Registry registry;
    registry.add("ghost", [](CLI::App&) {});
    const auto r = run(registry, {"ghost"});
    CHECK(r.status == sabpi::cli::exit_failure);
    CHECK(r.err.find("ghost") != std::string::npos);
  }
}
