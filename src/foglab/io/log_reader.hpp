// Streaming readers of recorded logs (SPEC.md "Log files"), chosen from the file's extension and first line:
//   .npy                     NumPy 1.0/2.0/3.0, little-endian: a structured array (one column per field) or a plain
//                            1-D (one column "0") or C-order 2-D (columns "0".."c-1") array of f8/f4/i8/i4/i2/i1/u*
//   .jsonl / .ndjson         JSON Lines: one flat object per line; the columns are the numeric keys of the first line
//   anything else            delimited text: comma, tab (.tsv) or whitespace separated; '#' lines and blank lines are
//                            skipped; a first row that is not all numbers is the header, otherwise the columns are
//                            named by 0-based index ("0", "1", ...)
// A reader returns the selected columns only, a block of rows at a time, so memory does not grow with the file.
// Every value returned is finite: a bad number, NaN, an infinity, a missing field, a ragged row or a truncated JSON
// line throws InputError "file:line: column: message" (for .npy, "line" is the 1-based record number).
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace foglab {

class LogReader {
 public:
  virtual ~LogReader() = default;

  // All columns of the file, in file order.
  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& path() const { return path_; }

  // The column `name_or_index` names: an exact column name, else a 0-based index. `option` names the command-line
  // option in the error message when there is no such column.
  std::size_t column_index(std::string_view name_or_index, const std::string& option) const;

  // Chooses the columns read() returns, in this order; call before the first read().
  void select(std::vector<std::size_t> indices);
  const std::vector<std::size_t>& selected() const { return selected_; }

  // Fills whole rows of the selected columns, row-major (out[r * selected().size() + c]), at most
  // out.size() / selected().size() rows. Returns the number of rows filled; 0 once the file is exhausted.
  virtual std::size_t read(std::span<double> out) = 0;

  // The number of rows when the format states it (.npy), for reserving memory; 0 when unknown.
  virtual std::size_t rows_hint() const { return 0; }

  // The file line (.npy: record number) of row `r` of the last block read().
  virtual long line_of(std::size_t r) const { return r < row_lines_.size() ? row_lines_[r] : 0; }

 protected:
  explicit LogReader(std::string path) : path_(std::move(path)) {}
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::size_t> selected_;
  std::vector<long> row_lines_;  // the reader fills it block by block
};

// Opens `path` and reads its header. Throws InputError when it cannot be read, is empty, or its header is bad.
std::unique_ptr<LogReader> open_log(const std::string& path);

// Reads the selected columns of the whole log into memory, column by column (for logs that fit: analyze).
std::vector<std::vector<double>> read_all_columns(LogReader& reader);

}  // namespace foglab
