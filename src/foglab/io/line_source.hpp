// Lines of a text file read in large chunks (no per-line allocation): next() hands out views that stay valid until
// the following call, without the '\n' (and without a trailing '\r'), with their 1-based line number.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace foglab {

class LineSource {
 public:
  explicit LineSource(const std::string& path);  // throws InputError when the file cannot be opened
  ~LineSource();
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

  std::string path_;
  std::FILE* file_ = nullptr;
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
