// SPDX-License-Identifier: MIT
#pragma once
// Running the real `sabpi` binary from a doctest test: where it is, whether this build tree
// has it, and a shell call that captures its output and exit status. Shared by tests/cli and
// tests/bench_cli.

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace sabpi::test {

namespace fs = std::filesystem;

inline const char* given_executable() {
  const char* given = std::getenv("SABPI_EXECUTABLE");
  return given != nullptr && *given != '\0' ? given : nullptr;
}

// <build>/tests/test_<component> -> <build>
inline fs::path build_dir() {
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path();
}

inline fs::path sabpi_executable() {
  if (const char* given = given_executable()) return given;
  return build_dir() / "bin" / "sabpi";
}

// False iff this build tree's CMakeCache.txt turns the tool off.
inline bool tree_builds_tool() {
  std::ifstream cache(build_dir() / "CMakeCache.txt");
  const std::string prefix = "SABPI_BUILD_TOOLS:BOOL=";
  for (std::string line; std::getline(cache, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    const std::string v = line.substr(prefix.size());
    return !(v == "OFF" || v == "FALSE" || v == "NO" || v == "0" || v.empty());
  }
  return true;
}

// Whether the binary's tests can run here; says why not.
inline bool have_cli() {
  if (given_executable() != nullptr || tree_builds_tool()) return true;
  MESSAGE("not run: this build tree is configured with SABPI_BUILD_TOOLS=OFF (no ",
          sabpi_executable().string(), "); set SABPI_EXECUTABLE to test a binary");
  return false;
}

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

struct Run {
  int status = -1;
  std::string out;  // what the command wrote to the pipe
};

// Runs `sabpi <args> <redirections>` through the shell; the caller's redirections choose what
// reaches the pipe (stdout by default).
inline Run run(const std::string& args) {
  const fs::path exe = sabpi_executable();
  REQUIRE_MESSAGE(fs::exists(exe), "no sabpi binary at ", exe.string(),
                  ": build the `sabpi` target (or set SABPI_EXECUTABLE)");
  const std::string command = shell_quote(exe.string()) + " " + args;
  Run r;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE_MESSAGE(pipe != nullptr, "popen failed: ", command);
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;)
    r.out.append(buf.data(), n);
  const int wait_status = ::pclose(pipe);
  REQUIRE_MESSAGE(WIFEXITED(wait_status), "the command did not exit normally: ", command);
  r.status = WEXITSTATUS(wait_status);
  return r;
}

// A scratch file in this test's build directory.
inline fs::path scratch(const std::string& name) {
  return fs::path(SABPI_TEST_BINARY_DIR) / name;
}

// A path quoted for the shell.
inline std::string shell_path(const fs::path& p) {
  return shell_quote(p.string());
}

// The whole content of a file ("" if it cannot be read).
inline std::string file_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace sabpi::test
