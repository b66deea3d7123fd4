// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `JsonWriter`: a small streaming JSON writer (output only), so that the library's exporters
/// need nothing beyond the standard library.

#include <charconv>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace sabpi {

/// \brief Writes one JSON value to a stream, token by token, with commas and (optionally)
/// indentation placed for the caller.
///
/// Strings are escaped per RFC 8259 (`"`, `\`, and control characters below U+0020; other
/// bytes, UTF-8 included, pass through). Finite doubles are printed with 17 significant
/// digits, which round-trips every double; NaN and infinities, which JSON cannot represent,
/// are written as `null`. Formatting is locale-independent (`std::to_chars`).
///
/// Misuse (a value where an object expects a key, closing the wrong container) throws
/// `std::logic_error`: it is a bug in the exporter, not bad input.
class JsonWriter {
 public:
  /// `indent` > 0 puts every member and element on its own line, indented by that many
  /// spaces per level; 0 writes everything on one line.
  explicit JsonWriter(std::ostream& out, int indent = 0) : out_(out), indent_(indent) {}

  JsonWriter& begin_object() { return open('{', Frame::object); }
  JsonWriter& end_object() { return close('}', Frame::object); }
  JsonWriter& begin_array() { return open('[', Frame::array); }
  JsonWriter& end_array() { return close(']', Frame::array); }

  /// The key of the next member of the innermost object.
  JsonWriter& key(std::string_view name) {
    if (stack_.empty() || stack_.back().kind != Frame::object || stack_.back().has_key)
      throw std::logic_error("JsonWriter: a key outside an object, or two keys in a row");
    separate();
    write_string(name);
    out_ << (indent_ > 0 ? ": " : ":");
    stack_.back().has_key = true;
    return *this;
  }

  JsonWriter& value(std::nullptr_t) { return raw("null"); }
  JsonWriter& value(bool b) { return raw(b ? "true" : "false"); }
  JsonWriter& value(std::string_view s) {
    before_value();
    write_string(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }

  /// Any integer type except `bool` and the character types.
  template <std::integral T>
  requires(!std::same_as<T, bool> && !std::same_as<T, char>) JsonWriter& value(T n) {
    char buf[24];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, n);
    (void)ec;  // 24 bytes hold any 64-bit integer
    return raw(std::string_view(buf, static_cast<std::size_t>(end - buf)));
  }

  /// A finite double with 17 significant digits; NaN and infinities as `null`.
  JsonWriter& value(double x) {
    if (!std::isfinite(x)) return raw("null");
    return raw(format_double(x));
  }
  JsonWriter& value(float x) { return value(static_cast<double>(x)); }

  /// `key(name).value(v)`.
  template <class T>
  JsonWriter& member(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

  /// True once one complete top-level value has been written.
  bool complete() const { return stack_.empty() && wrote_top_; }

  /// A double as this writer prints it (17 significant digits, shortest exponent form).
  static std::string format_double(double x) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
    if (ec != std::errc()) throw std::logic_error("JsonWriter: to_chars failed");
    return std::string(buf, end);
  }

  /// `s` as a JSON string literal, quotes included.
  static std::string quote(std::string_view s) {
    std::string out;
    out.reserve(s.size() + 2);
    out += '"';
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      switch (c) {
        case '"':
          out += "\\\"";
          break;
        case '\\':
          out += "\\\\";
          break;
        case '\b':
          out += "\\b";
          break;
        case '\f':
          out += "\\f";
          break;
        case '\n':
          out += "\\n";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\t':
          out += "\\t";
          break;
        default:
          if (c < 0x20) {
            static constexpr char hex[] = "0123456789abcdef";
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 0xF];
          } else {
            out += ch;
          }
      }
    }
    out += '"';
    return out;
  }

 private:
  struct Frame {
    enum Kind { object, array } kind;
    bool empty = true;
    bool has_key = false;  // objects: a key was written and awaits its value
  };

  JsonWriter& open(char bracket, Frame::Kind kind) {
    before_value();
    out_ << bracket;
    stack_.push_back({kind});
    return *this;
  }

  JsonWriter& close(char bracket, Frame::Kind kind) {
    if (stack_.empty() || stack_.back().kind != kind || stack_.back().has_key)
      throw std::logic_error("JsonWriter: closing a container that is not open");
    const bool empty = stack_.back().empty;
    stack_.pop_back();
    if (!empty) newline();
    out_ << bracket;
    if (stack_.empty()) wrote_top_ = true;
    return *this;
  }

  JsonWriter& raw(std::string_view token) {
    before_value();
    out_ << token;
    return *this;
  }

  // Where a value may go: at the top (once), after a key, or as an array element.
  void before_value() {
    if (stack_.empty()) {
      if (wrote_top_) throw std::logic_error("JsonWriter: a second top-level value");
      return;
    }
    Frame& f = stack_.back();
    if (f.kind == Frame::object) {
      if (!f.has_key) throw std::logic_error("JsonWriter: an object member without a key");
      f.has_key = false;
    } else {
      separate();
    }
  }

  // The comma and line break before a member or element.
  void separate() {
    Frame& f = stack_.back();
    if (!f.empty) out_ << ',';
    f.empty = false;
    newline();
  }

  void newline() {
    if (indent_ <= 0) return;
    out_ << '\n';
    for (std::size_t i = 0; i < stack_.size() * static_cast<std::size_t>(indent_); ++i) out_ << ' ';
  }

  void write_string(std::string_view s) { out_ << quote(s); }

  std::ostream& out_;
  int indent_;
  std::vector<Frame> stack_;
  bool wrote_top_ = false;
};

}  // namespace sabpi
