#pragma once
// A small streaming JSON emitter (RFC 8259) for run summaries. Strings are escaped correctly: quote,
// backslash and control characters are escaped, valid UTF-8 passes through, and bytes that are not valid
// UTF-8 become U+FFFD (so the output is always valid JSON that Python's json module reads).
// Numbers: integers exactly; finite doubles with fmt's "{}" (shortest text that reads back to the same
// double), with ".0" added when that text looks like an integer so readers keep the type; NaN and +-inf,
// which JSON cannot express, are written as null.
#include <cmath>
#include <concepts>
#include <cstdint>
#include <fmt/format.h>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace demps::io {

namespace detail {
/// Length of the valid UTF-8 sequence at s[i], or 0 if it is not one (overlong, surrogate, > U+10FFFF).
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i) noexcept {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t len = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong 3-byte forms
    if (c == 0xED) hi = 0x9F;  // no UTF-16 surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else
    return 0;
  if (i + len > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return len;
}
}  // namespace detail

/// s as a JSON string literal, quotes included.
inline std::string json_quote(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    switch (c) {
      case '"': out += "\\\""; ++i; continue;
      case '\\': out += "\\\\"; ++i; continue;
      case '\b': out += "\\b"; ++i; continue;
      case '\f': out += "\\f"; ++i; continue;
      case '\n': out += "\\n"; ++i; continue;
      case '\r': out += "\\r"; ++i; continue;
      case '\t': out += "\\t"; ++i; continue;
      default: break;
    }
    if (c < 0x20 || c == 0x7f) {
      fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
      ++i;
      continue;
    }
    const std::size_t len = detail::utf8_sequence_length(s, i);
    if (len == 0) {
      out += "\\ufffd";
      ++i;
    } else {
      out.append(s, i, len);
      i += len;
    }
  }
  out += '"';
  return out;
}

/// Builds one JSON document. Misuse (a value where a key is due, unbalanced end_*) throws std::logic_error:
/// that is a bug in the caller, not a run-time condition.
class JsonWriter {
public:
  /// indent > 0: one member per line, indented; 0: everything on one line.
  explicit JsonWriter(int indent = 2) : indent_(indent) {}

  JsonWriter& begin_object() { return open('{', Frame::object); }
  JsonWriter& end_object() { return close('}', Frame::object); }
  JsonWriter& begin_array() { return open('[', Frame::array); }
  JsonWriter& end_array() { return close(']', Frame::array); }

  JsonWriter& key(std::string_view k) {
    if (stack_.empty() || stack_.back().kind != Frame::object || key_pending_)
      throw std::logic_error("JsonWriter: key outside an object or twice in a row");
    separate();
    out_ += json_quote(k);
    out_ += indent_ > 0 ? ": " : ":";
    key_pending_ = true;
    return *this;
  }

  JsonWriter& null() { return raw("null"); }
  JsonWriter& value(bool b) { return raw(b ? "true" : "false"); }
  JsonWriter& value(std::string_view s) { return raw(json_quote(s)); }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  template <std::integral I>
    requires(!std::same_as<I, bool>)
  JsonWriter& value(I i) {
    return raw(fmt::format("{}", i));
  }
  template <std::floating_point F>
  JsonWriter& value(F x) {
    // JSON has no NaN or infinity; null is what JavaScript's JSON.stringify writes for them too.
    if (!std::isfinite(x)) return null();
    std::string text = fmt::format("{}", static_cast<double>(x));
    // Keep a double a double for the reader ("7.0", not "7", which Python would read as an int).
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return raw(text);
  }

  /// The finished document (with a final newline). Throws std::logic_error if it is not complete.
  const std::string& str() {
    if (!stack_.empty() || !done_) throw std::logic_error("JsonWriter: document not complete");
    if (out_.empty() || out_.back() != '\n') out_ += '\n';
    return out_;
  }

private:
  struct Frame {
    enum Kind { object, array } kind;
    std::size_t count;
  };

  void check_value_allowed() {
    if (done_) throw std::logic_error("JsonWriter: more than one top-level value");
    if (!stack_.empty() && stack_.back().kind == Frame::object && !key_pending_)
      throw std::logic_error("JsonWriter: value in an object without a key");
  }
  void separate() {  // before an array element or an object key
    Frame& f = stack_.back();
    if (f.count++ > 0) out_ += ',';
    newline(stack_.size());
  }
  void newline(std::size_t depth) {
    if (indent_ <= 0) return;
    out_ += '\n';
    out_.append(depth * static_cast<std::size_t>(indent_), ' ');
  }
  void before_value() {
    check_value_allowed();
    if (!stack_.empty() && stack_.back().kind == Frame::array) separate();
    key_pending_ = false;
  }
  JsonWriter& raw(std::string_view text) {
    before_value();
    out_ += text;
    if (stack_.empty()) done_ = true;
    return *this;
  }
  JsonWriter& open(char c, Frame::Kind kind) {
    before_value();
    out_ += c;
    stack_.push_back({kind, 0});
    return *this;
  }
  JsonWriter& close(char c, Frame::Kind kind) {
    if (stack_.empty() || stack_.back().kind != kind || key_pending_)
      throw std::logic_error("JsonWriter: unbalanced end or key without value");
    const bool had_members = stack_.back().count > 0;
    stack_.pop_back();
    if (had_members) newline(stack_.size());
    out_ += c;
    if (stack_.empty()) done_ = true;
    return *this;
  }

  int indent_;
  std::string out_;
  std::vector<Frame> stack_;
  bool key_pending_ = false;
  bool done_ = false;
};

}  // namespace demps::io
