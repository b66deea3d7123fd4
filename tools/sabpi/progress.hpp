// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A one-line progress display on stderr for long-running subcommands (`plan`, later `bench`).
///
/// On a terminal the line redraws in place with '\r', at most 10 times a second; otherwise
/// (a log file, a pipe) it prints plain lines, at most one a second, so logs stay short.
/// `finish()` prints the last state once more (if it was not the last line shown) and ends
/// the line. Disabled, it prints nothing.

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace sabpi::cli {

class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;

  /// `enabled` false: a no-op. `interactive` defaults to isatty(2).
  explicit ProgressLine(bool enabled, std::FILE* out = stderr)
      : ProgressLine(enabled, out, ::isatty(::fileno(out)) != 0) {}
  ProgressLine(bool enabled, std::FILE* out, bool interactive)
      : enabled_(enabled),
        interactive_(interactive),
        out_(out),
        interval_(interactive ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000)) {}

  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { finish(); }

  /// Records the latest state; draws it if the throttle allows.
  void update(std::uint64_t iteration, std::size_t nodes, double value, double seconds) {
    if (!enabled_ || finished_) return;
    char buf[160];
    std::snprintf(buf, sizeof buf, "iteration %llu  nodes %zu  value %.6f  elapsed %.1fs",
                  static_cast<unsigned long long>(iteration), nodes, value, seconds);
    pending_ = buf;
    const Clock::time_point now = Clock::now();
    if (shown_any_ && now - last_draw_ < interval_) return;
    draw();
    last_draw_ = now;
  }

  /// Shows the last state (if not already shown) and ends the line. Idempotent.
  void finish() {
    if (!enabled_ || finished_) return;
    finished_ = true;
    if (!pending_.empty()) draw();
    if (interactive_ && shown_any_) std::fputc('\n', out_);
    std::fflush(out_);
  }

 private:
  void draw() {
    if (interactive_) {
      // Blank out what is left of a longer previous line.
      std::string line = '\r' + pending_;
      if (pending_.size() < width_) line.append(width_ - pending_.size(), ' ');
      width_ = pending_.size();
      std::fputs(line.c_str(), out_);
    } else {
      std::fputs(pending_.c_str(), out_);
      std::fputc('\n', out_);
    }
    std::fflush(out_);
    pending_.clear();
    shown_any_ = true;
  }

  bool enabled_;
  bool interactive_;
  std::FILE* out_;
  Clock::duration interval_;
  Clock::time_point last_draw_{};
  std::string pending_;
  std::size_t width_ = 0;
  bool shown_any_ = false;
  bool finished_ = false;
};

}  // namespace sabpi::cli
