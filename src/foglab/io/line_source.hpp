// Lines of a text file read in large chunks (no per-line allocation): next() hands out views that stay valid until
// the following call, without the '\n' (and without a trailing '\r'), with their 1-based line number.
// The file must be a regular file (core/input_file.hpp). A line longer than kMaxLineBytes is an InputError naming it:
// a log row of a few hundred numbers is a few kB, and the buffer (which grows to hold one line) stays bounded.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "foglab/core/input_file.hpp"

namespace foglab {

class LineSource {
 public:
  static constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

  // Throws InputError when the file cannot be opened or is not a regular file; `what` names it ("log").
  explicit LineSource(const std::string& path, std::string_view what = "log");
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  bool next(std::string_view& line);
  // Hands the line last returned back: the following next() returns it again, with its number (one line deep).
  // A reader that had to look at a first row to know the file's shape keeps no copy of it.
  void unread() { replay_ = true; }
  long line_number() const { return line_; }
  // True when the last line returned had no '\n' (the file ended inside it).
  bool last_line_unterminated() const { return unterminated_; }

 private:
  bool refill();
  [[noreturn]] void throw_line_too_long() const;

  std::string path_;
  FilePtr file_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool eof_ = false;
  bool unterminated_ = false;
  long line_ = 0;
  std::string_view last_;
  bool replay_ = false;
};

}  // namespace foglab
