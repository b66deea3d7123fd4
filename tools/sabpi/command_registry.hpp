// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The `sabpi` tool's subcommand registry and its exit-status contract.
///
/// Every `tools/sabpi/*.cpp` is linked into `bin/sabpi`; a file adds a subcommand by registering
/// a setup function at namespace scope, with no edit to `main.cpp`:
///
///     SABPI_REGISTER_COMMAND(ltlf, [](CLI::App& parent) -> sabpi::cli::Run {
///       auto* cmd = parent.add_subcommand("ltlf", "Translate an LTLf formula to a DFA");
///       auto formula = std::make_shared<std::string>();
///       cmd->add_option("formula", *formula, "the formula")->required();
///       return [formula] { ...; return sabpi::cli::exit_success; };
///     });
///
/// The setup adds exactly one subcommand, named as registered, with its options bound to state
/// the returned closure owns; the closure runs once, after parsing, iff that subcommand was
/// given. A setup may return nothing (or an empty `Run`) and use CLI11's own callbacks instead.
///
/// Exit statuses: `exit_success` (0), `exit_failure` (1: a well-formed request that failed),
/// `exit_usage` (2: bad usage or input), `exit_interrupted` (130: ended by SIGINT or SIGTERM,
/// with the best result so far written and reported; atomic_file.hpp). CLI11's parse errors give 2,
/// with CLI11's message and "run 'sabpi <cmd> --help'" on stderr. A command reports bad input that
/// CLI11 cannot see (a malformed formula, an unreadable problem file) by throwing `UsageError`
/// (message on stderr, 2); any other exception gives 1; otherwise the status is what its `Run`
/// returns.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sabpi::cli {

/// The command did what was asked.
inline constexpr int exit_success = 0;
/// A well-formed request that failed (no policy reached the target, an I/O error).
inline constexpr int exit_failure = 1;
/// Bad usage or bad input: an unknown option, a malformed formula or problem file.
inline constexpr int exit_usage = 2;

/// Ended by SIGINT or SIGTERM (128 + SIGINT, as shells report Ctrl-C).
inline constexpr int exit_interrupted = 130;

/// Thrown by a command for bad usage or input: its message goes to stderr, the status is 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs a parsed subcommand and returns its exit status.
using Run = std::function<int()>;
/// Adds one subcommand to `parent` and returns what runs it (possibly empty: nothing to run).
using Setup = std::function<Run(CLI::App& parent)>;

/// The subcommands of one program, and the dispatch that enforces the exit-status contract.
class Registry {
 public:
  /// Registers `setup`, a callable taking `CLI::App&` and returning `Run` or `void`, that adds
  /// the subcommand `name`. Returns true, so that a namespace-scope initialiser can call it.
  template <class F>
  requires std::is_invocable_v<F&, CLI::App&>
  bool add(std::string name, F setup) {
    if constexpr (std::is_void_v<std::invoke_result_t<F&, CLI::App&>>) {
      entries_.push_back({std::move(name), [setup = std::move(setup)](CLI::App& parent) mutable {
                            setup(parent);
                            return Run{};
                          }});
    } else {
      entries_.push_back({std::move(name), Setup(std::move(setup))});
    }
    return true;
  }

  /// Parses `argv`, runs the subcommand it names and returns the exit status; `--help` and
  /// `--version` (which prints "sabpi <version>") go to `out`, diagnostics to `err`.
  int run(int argc, const char* const* argv, const std::string& version, std::ostream& out,
          std::ostream& err) const {
    CLI::App app{
        "sabpi: sampling-based task and kinodynamic motion planning under semantic "
        "uncertainty (LTLf tasks, hidden region labels)",
        "sabpi"};
    app.set_version_flag("--version", "sabpi " + version);
    app.failure_message([](const CLI::App* parsed, const CLI::Error& e) {
      return std::string(e.what()) + "\nrun '" + command_path(*parsed) + " --help'\n";
    });
    try {
      struct Bound {
        CLI::App* command;
        Run run;
      };
      std::vector<Bound> bound;
      for (const Entry* entry : sorted_entries()) {
        Run run = entry->setup(app);
        bound.push_back({find_subcommand(app, entry->name), std::move(run)});
      }
      if (!bound.empty()) app.require_subcommand(1);
      if (const std::string unknown = unknown_option(app, argc, argv); !unknown.empty()) {
        err << unknown;
        return exit_usage;
      }
      try {
        app.parse(argc, argv);
      } catch (const CLI::ParseError& e) {
        return app.exit(e, out, err) == 0 ? exit_success : exit_usage;
      }
      for (const Bound& b : bound) {
        if (b.command->parsed()) return b.run ? b.run() : exit_success;
      }
      out << app.help();
      return exit_success;
    } catch (const UsageError& e) {
      const std::string path = command_path(app);
      err << path << ": " << e.what() << "\nrun '" << path << " --help'\n";
      return exit_usage;
    } catch (const std::exception& e) {
      err << command_path(app) << ": error: " << e.what() << '\n';
      return exit_failure;
    }
  }

 private:
  struct Entry {
    std::string name;
    Setup setup;
  };

  // The first option in argv that the subcommand it follows (or an ancestor) does not have,
  // as a message naming the closest valid option; "" when all are known. Checked before
  // CLI11 parses, which would report a missing required option instead of the typo.
  static std::string unknown_option(CLI::App& app, int argc, const char* const* argv) {
    CLI::App* at = &app;
    std::string path = app.get_name();
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--") return {};
      if (arg.size() < 2 || arg[0] != '-') {
        for (CLI::App* sub : at->get_subcommands([](CLI::App*) { return true; }))
          if (sub->get_name() == arg) {
            at = sub;
            path += ' ' + arg;
            break;
          }
        continue;
      }
      if (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.') continue;  // -1
      // "--name=value" and "-abc" (grouped short flags: the first names the option)
      const std::string name = arg[1] == '-' ? arg.substr(0, arg.find('=')) : arg.substr(0, 2);
      std::string closest;
      std::size_t best = std::string::npos;
      bool known = false;
      for (const CLI::App* a = at; a != nullptr && !known; a = a->get_parent()) {
        for (const CLI::Option* o : a->get_options()) {
          std::vector<std::string> names;
          for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
          for (const std::string& s : o->get_snames()) names.push_back("-" + s);
          for (const std::string& n : names) {
            if (n == name) known = true;
            const std::size_t d = edit_distance(n, name);
            if (d < best) {
              best = d;
              closest = n;
            }
          }
        }
      }
      if (known) continue;
      return path + ": unknown option '" + name + "'" +
             (closest.empty() ? std::string() : " (did you mean '" + closest + "'?)") + "\nrun '" +
             path + " --help'\n";
    }
    return {};
  }

  static std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
        diagonal = up;
      }
    }
    return row[b.size()];
  }

  // Registration order across translation units is unspecified: sort, so help is stable.
  std::vector<const Entry*> sorted_entries() const {
    std::vector<const Entry*> sorted;
    for (const Entry& e : entries_) sorted.push_back(&e);
    std::sort(sorted.begin(), sorted.end(),
              [](const Entry* a, const Entry* b) { return a->name < b->name; });
    return sorted;
  }

  static CLI::App* find_subcommand(CLI::App& app, const std::string& name) {
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      if (sub->get_name() == name) return sub;
    }
    throw std::logic_error("the setup of command '" + name + "' added no subcommand '" + name +
                           "'");
  }

  // "sabpi ltlf ...": the chain of subcommands selected so far.
  static std::string command_path(const CLI::App& app) {
    std::string path = app.get_name();
    for (const CLI::App* at = &app;;) {
      const std::vector<CLI::App*> selected = at->get_subcommands();
      if (selected.empty()) return path;
      at = selected.front();
      path += ' ' + at->get_name();
    }
  }

  std::vector<Entry> entries_;
};

/// The registry of the `sabpi` program.
inline Registry& registry() {
  static Registry instance;
  return instance;
}

/// Registers a subcommand of `sabpi`; see `Registry::add`.
template <class F>
bool register_command(std::string name, F setup) {
  return registry().add(std::move(name), std::move(setup));
}

}  // namespace sabpi::cli

/// Registers the subcommand `name` of `sabpi` with the setup callable that follows, at namespace
/// scope of any `tools/sabpi/*.cpp`.
#define SABPI_REGISTER_COMMAND(name, ...)                          \
  [[maybe_unused]] static const bool sabpi_cli_registered_##name = \
      ::sabpi::cli::register_command(#name, __VA_ARGS__)
