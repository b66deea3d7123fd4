// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Output files of the `sabpi` tool that are never seen half-written, and its handling of
/// SIGINT and SIGTERM.
///
/// Every file the tool writes (policy JSON, pictures, bench CSVs, merged CSVs, figures) goes
/// through `AtomicFile`: the text is written to a temporary file in the target's directory
/// (`.<name>.tmp-<pid>-<n>`) and renamed over the target only once it is complete, so a
/// reader, a crash or a kill sees the old file, no file, or the complete new one; never a
/// truncated one. Creating the temporary file at once also checks the path before any work.
///
/// Signals: `install_signal_handlers()` (called by main) makes SIGINT and SIGTERM remove the
/// temporary files that are still open and exit with status `exit_interrupted` (130). Inside
/// an `InterruptScope` (a solve, an evaluation, the bench grid, a merge) the first signal only
/// raises `interrupted()`, which the code polls, so that it can finish with the best result
/// so far; a second signal exits at once, as above.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>

#include "command_registry.hpp"

namespace sabpi::cli {

namespace detail {

/// Temporary files still open, readable from a signal handler: a fixed table of paths, each
/// slot published by setting its flag after the path is written.
struct TempRegistry {
  static constexpr int slots = 64;
  static constexpr std::size_t path_max = 4096;
  char paths[slots][path_max];
  volatile std::sig_atomic_t used[slots];
};

inline TempRegistry& temp_registry() {
  static TempRegistry registry{};
  return registry;
}

inline volatile std::sig_atomic_t& interrupt_count() {
  static volatile std::sig_atomic_t count = 0;
  return count;
}

inline volatile std::sig_atomic_t& scope_depth() {
  static volatile std::sig_atomic_t depth = 0;
  return depth;
}

/// Removes every registered temporary file and ends the process: async-signal-safe.
inline void remove_temporaries_and_exit() {
  TempRegistry& r = temp_registry();
  for (int i = 0; i < TempRegistry::slots; ++i)
    if (r.used[i]) ::unlink(r.paths[i]);
  ::_exit(exit_interrupted);
}

extern "C" inline void on_signal(int) {
  const std::sig_atomic_t seen = interrupt_count();
  interrupt_count() = seen + 1;
  if (scope_depth() == 0 || seen > 0) remove_temporaries_and_exit();
}

inline int register_temporary(const std::string& path) {
  TempRegistry& r = temp_registry();
  if (path.size() >= TempRegistry::path_max) return -1;
  for (int i = 0; i < TempRegistry::slots; ++i) {
    if (r.used[i]) continue;
    std::memcpy(r.paths[i], path.c_str(), path.size() + 1);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    r.used[i] = 1;
    return i;
  }
  return -1;
}

inline void unregister_temporary(int slot) {
  if (slot >= 0) temp_registry().used[slot] = 0;
}

}  // namespace detail

/// SIGINT and SIGTERM: see the file comment. Idempotent.
inline void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = detail::on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking read returns EINTR and the poll sees the flag
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

/// Whether SIGINT or SIGTERM arrived (inside an `InterruptScope`).
inline bool interrupted() {
  return detail::interrupt_count() > 0;
}

/// While alive, the first SIGINT or SIGTERM only sets `interrupted()`.
class InterruptScope {
 public:
  InterruptScope() { detail::scope_depth() = detail::scope_depth() + 1; }
  ~InterruptScope() { detail::scope_depth() = detail::scope_depth() - 1; }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// An `InterruptScope` whose first signal also requests a stop on `token()`, for library code
/// that takes a `std::stop_token` (`Limits::stop`, `evaluate_policy`): a thread polls
/// `interrupted()` every 10 ms (a signal handler may not call `request_stop`).
class InterruptWatch {
 public:
  InterruptWatch()
      : thread_([this](std::stop_token own) {
          while (!own.stop_requested()) {
            if (interrupted()) {
              source_.request_stop();
              return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
          }
        }) {}
  std::stop_token token() const { return source_.get_token(); }

 private:
  InterruptScope scope_;
  std::stop_source source_;
  std::jthread thread_;  // declared last: stopped and joined first
};

/// \brief A file written in full or not at all: text goes to a temporary file beside `path`
/// and `commit()` renames it over `path`. Destroyed uncommitted, it removes the temporary file
/// and leaves `path` as it was.
class AtomicFile {
 public:
  /// Creates the temporary file; throws std::runtime_error naming `what` and `path` when the
  /// directory cannot take it.
  AtomicFile(std::string path, std::string_view what) : path_(std::move(path)), what_(what) {
    namespace fs = std::filesystem;
    const fs::path target(path_);
    if (path_.empty() || target.filename().empty())
      throw std::runtime_error("cannot write the " + what_ + " '" + path_ + "': not a file name");
    std::error_code ec;
    if (fs::is_directory(target, ec))
      throw std::runtime_error("cannot write the " + what_ + " '" + path_ + "': is a directory");
    static int counter = 0;
    const fs::path dir = target.parent_path();
    temp_ = (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                    std::to_string(counter++)))
                .string();
    slot_ = detail::register_temporary(temp_);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      const int err = errno;
      detail::unregister_temporary(slot_);
      throw std::runtime_error("cannot write the " + what_ + " '" + path_ +
                               "': " + std::strerror(err));
    }
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() { discard(); }

  /// Appends `text` to the temporary file; throws on a write error.
  void write(std::string_view text) {
    if (fd_ < 0) throw std::logic_error("AtomicFile::write after commit or discard");
    while (!text.empty()) {
      const ::ssize_t n = ::write(fd_, text.data(), text.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(errno);
      text.remove_prefix(static_cast<std::size_t>(n));
    }
  }

  /// Makes the written text the content of `path` (flushed to disk first). Throws on failure,
  /// leaving `path` as it was.
  void commit() {
    if (fd_ < 0) throw std::logic_error("AtomicFile::commit twice");
    if (::fsync(fd_) != 0 && errno != EINVAL) fail(errno);
    if (::close(fd_) != 0) {
      fd_ = -1;
      fail(errno);
    }
    fd_ = -1;
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail(errno);
    detail::unregister_temporary(slot_);
    slot_ = -1;
    committed_ = true;
  }

  /// Removes the temporary file; `path` stays as it was. Idempotent.
  void discard() noexcept {
    if (committed_) return;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temp_.empty()) ::unlink(temp_.c_str());
    detail::unregister_temporary(slot_);
    slot_ = -1;
    temp_.clear();
  }

  const std::string& path() const { return path_; }
  bool committed() const { return committed_; }

 private:
  [[noreturn]] void fail(int err) {
    const std::string message =
        "could not write the " + what_ + " '" + path_ + "': " + std::strerror(err);
    discard();
    throw std::runtime_error(message);
  }

  std::string path_;
  std::string what_;
  std::string temp_;
  int fd_ = -1;
  int slot_ = -1;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically (see `AtomicFile`).
inline void write_file_atomically(const std::string& path, std::string_view text,
                                  std::string_view what) {
  AtomicFile file(path, what);
  file.write(text);
  file.commit();
}

}  // namespace sabpi::cli
