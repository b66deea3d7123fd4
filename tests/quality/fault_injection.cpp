// SPDX-License-Identifier: MIT
// quality.fault_injection: kills the `sabpi` tool at random points (during a solve, an
// evaluation, between bench rows, while a merge or a plot writes) with SIGKILL, SIGINT, SIGTERM
// or two SIGINTs, and checks that every output file on disk is then absent, the old version,
// or complete and valid; that a graceful signal leaves no temporary file behind and ends with
// status 130 (or 0, when the tool finished first; or death by the signal when it came before
// main() installed the handlers, when nothing is written yet).
//
//     fault_injection <sabpi executable> <scratch directory> [seed]
//
// Random delays come from a seeded generator (default seed 1): a failure names the seed, the
// command, the signal and the delay, so that it can be replayed.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A complete file of its kind; `why` says what is wrong otherwise.
bool valid_json(const std::string& text, std::string& why) {
  try {
    const auto j = nlohmann::json::parse(text);
    if (!j.is_object()) why = "not a JSON object";
    return j.is_object();
  } catch (const std::exception& e) {
    why = e.what();
    return false;
  }
}

bool valid_svg(const std::string& text, std::string& why) {
  if (text.find("<svg") == std::string::npos || !ends_with(text, "</svg>\n")) {
    why = "not a complete SVG (" + std::to_string(text.size()) + " bytes)";
    return false;
  }
  return true;
}

// A CSV whose header starts with `header_start`, every line complete and as wide as the header.
std::function<bool(const std::string&, std::string&)> valid_csv(std::string header_start) {
  return [header_start](const std::string& text, std::string& why) {
    if (text.rfind(header_start, 0) != 0 || !ends_with(text, "\n")) {
      why = "no header or an unfinished last line";
      return false;
    }
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    const auto width = std::count(line.begin(), line.end(), ',');
    for (int n = 2; std::getline(in, line); ++n)
      if (std::count(line.begin(), line.end(), ',') != width) {
        why = "line " + std::to_string(n) + " has another width than the header";
        return false;
      }
    return true;
  };
}

struct Output {
  fs::path path;
  std::function<bool(const std::string&, std::string&)> valid;
  std::string old;  // the content before the run ("" with `had_old` false: absent)
  bool had_old = false;
};

struct Signal {
  const char* name;
  int number;
  bool twice;
};
constexpr Signal signals[] = {
    {"SIGKILL", SIGKILL, false},
    {"SIGINT", SIGINT, false},
    {"SIGTERM", SIGTERM, false},
    {"SIGINT twice", SIGINT, true},
};

int failures = 0;
int graceful = 0;  // runs that a SIGINT or SIGTERM ended with status 130

// Runs argv in `dir`, sends `sig` after `delay_ms`, waits, and checks the outputs.
void inject(const fs::path& dir, const std::vector<std::string>& argv, std::vector<Output> outputs,
            const Signal& sig, int delay_ms, const std::string& label) {
  for (Output& o : outputs) {
    o.had_old = fs::exists(o.path);
    if (o.had_old) o.old = read(o.path);
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(pid, sig.number);
  if (sig.twice) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ::kill(pid, sig.number);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string what = label + " (" + sig.name + " after " + std::to_string(delay_ms) + " ms)";
  const auto fail = [&](const std::string& message) {
    ++failures;
    std::cout << "FAIL " << what << ": " << message << '\n';
  };
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // Killed by the signal itself: it came before main() installed the handlers, when nothing
  // is written yet (the file checks below still apply).
  const bool before_main = WIFSIGNALED(status) && WTERMSIG(status) == sig.number;
  if (sig.number != SIGKILL && !before_main && !(code == 130 || code == 0))
    fail("exit status " + std::to_string(code) + ", not 130 or 0");
  if (sig.number != SIGKILL && code == 130) ++graceful;
  for (const Output& o : outputs) {
    if (!fs::exists(o.path)) {
      if (o.had_old) fail(o.path.filename().string() + ": the old version is gone");
      continue;
    }
    const std::string now = read(o.path);
    if (o.had_old && now == o.old) continue;
    std::string why;
    if (!o.valid(now, why)) fail(o.path.filename().string() + ": " + why);
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind('.', 0) == 0 && name.find(".tmp-") != std::string::npos) {
      if (sig.number != SIGKILL) fail("temporary file left behind: " + name);
      fs::remove(entry.path());  // a SIGKILL cannot clean up: remove it for the next round
    }
  }
  std::cout << "ok   " << what << ": status " << code << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: fault_injection SABPI SCRATCH_DIR [SEED]\n";
    return 2;
  }
  const std::string sabpi = fs::absolute(argv[1]).string();
  const fs::path dir = fs::absolute(argv[2]) / "fault_injection";
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  fs::remove_all(dir);
  fs::create_directories(dir / "fig");
  std::mt19937_64 rng(seed);
  const auto pick = [&](int lo, int hi) {
    return static_cast<int>(std::uniform_int_distribution<int>(lo, hi)(rng));
  };

  // Old versions: valid files of each kind, which a killed run must not damage.
  write(dir / "policy.json", "{\"old\": true}\n");
  write(dir / "workspace.svg", "<svg old=\"1\"></svg>\n");
  write(dir / "runs.csv", "env,algorithm\nold,old\n");

  const std::string runs_head = "env,algorithm,trial,seed,prior_seed,time_limit,value";
  for (int i = 0; i < 12; ++i) {
    const Signal& sig = signals[i % 4];
    inject(dir,
           {sabpi, "plan", "--env", i % 2 ? "rock-sample" : "door-key", "--time", "0.4", "-q",
            "--evaluate", "3000", "--policy-json", "policy.json", "--svg", "workspace.svg",
            "--svg-tree", "tree.svg"},
           {{dir / "policy.json", valid_json},
            {dir / "workspace.svg", valid_svg},
            {dir / "tree.svg", valid_svg}},
           sig, pick(0, 900), "plan (solve, evaluate, write)");
  }
  for (int i = 0; i < 8; ++i) {
    inject(
        dir,
        {sabpi, "bench", "--envs", "fork,door-key", "--algorithms", "sabpi,rrt", "--trials", "2",
         "--iterations", "15", "--no-bound", "-q", "--csv", "runs.csv", "--trace", "trace.csv"},
        {{dir / "runs.csv", valid_csv(runs_head)},
         {dir / "trace.csv",
          valid_csv(
              "env,algorithm,trial,seconds,value,time_limit,iteration_limit,base_seed,version")}},
        signals[i % 4], pick(0, 600), "bench grid (between and during rows)");
  }
  // A large merge: shards of 40000 rows each, so that reading and writing take a while.
  if (!fs::exists(dir / "shard1.csv") || !fs::exists(dir / "shard2.csv")) {
    for (int shard = 1; shard <= 2; ++shard) {
      std::string text =
          "env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,iterations,nodes,"
          "seconds,iteration_limit,base_seed,version\n";
      for (int t = shard - 1; t < 80000; t += 2)
        text += "fork,sabpi," + std::to_string(t) + ",1,2,,0.5,0.9,10,100,0.01,10,1,x\n";
      write(dir / ("shard" + std::to_string(shard) + ".csv"), text);
    }
  }
  for (int i = 0; i < 8; ++i) {
    inject(dir, {sabpi, "bench", "merge", "-o", "runs.csv", "shard1.csv", "shard2.csv"},
           {{dir / "runs.csv", valid_csv(runs_head)}}, signals[i % 4], pick(0, 120),
           "bench merge (while reading and writing)");
  }
  for (int i = 0; i < 6; ++i) {
    inject(dir, {sabpi, "bench", "plot", "--csv", "runs.csv", "--out", "fig"},
           {{dir / "fig" / "values.svg", valid_svg}, {dir / "fig" / "ratio.svg", valid_svg}},
           signals[i % 4], pick(0, 60), "bench plot (while writing figures)");
  }
  // The handlers must have done their work in some runs, not only the start-up window.
  if (graceful < 10) {
    ++failures;
    std::cout << "FAIL only " << graceful << " runs ended gracefully with status 130\n";
  }
  std::cout << (failures == 0 ? "all outputs absent, old or complete" : "FAILED") << " (seed "
            << seed << ", " << failures << " failures, " << graceful << " graceful stops)\n";
  return failures == 0 ? 0 : 1;
}
