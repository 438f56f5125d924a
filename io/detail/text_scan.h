// Small, fast, allocation-free scanning of text mesh formats: lines, whitespace-separated tokens, and numbers
// by std::from_chars (exact round-trip for doubles, no locale).
#pragma once

#include <charconv>
#include <cstddef>
#include <string_view>

namespace graspkit::io::detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// Reads tokens off one line (or off any span of text, newlines counting as spaces when `span_lines`).
class Tokens {
 public:
  explicit Tokens(std::string_view text, bool span_lines = false) : text_(text), span_lines_(span_lines) {}

  std::string_view next() {
    skip_space();
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    return text_.substr(begin, pos_ - begin);
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::size_t offset() const { return pos_; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && (is_space(text_[pos_]) || (span_lines_ && text_[pos_] == '\n'))) ++pos_;
  }
  std::string_view text_;
  bool span_lines_;
  std::size_t pos_ = 0;
};

/// Parses the whole token as a number; false if it is not one (an empty token included). Accepts a leading
/// '+', which from_chars does not.
template <typename Number>
bool parse_number(std::string_view token, Number& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), out);
  return error == std::errc() && end == token.data() + token.size();
}

/// Iterates the lines of a text, without their terminators; counts them for error messages.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }  // of the line last returned, from 1
  std::size_t offset() const { return pos_; }     // of the line after it

 private:
  std::string_view text_;
  std::size_t pos_ = 0, number_ = 0;
};

}  // namespace graspkit::io::detail
