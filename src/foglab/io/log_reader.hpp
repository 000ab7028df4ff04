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
// Resource limits (checked where the input enters, never clamped): at most max_rows rows (open_log's argument, the
// CLI's --max-rows), at most kMaxLogColumns columns, lines of at most LineSource::kMaxLineBytes, and a .npy header of
// at most kMaxNpyHeaderBytes whose shape must fit the file's actual size. Values may further be bounded per selected
// column (bound_values): a finite 1e308 is no rate, and its square overflows the analysis.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace foglab {

// The default of open_log's max_rows: 1e8 samples is 11 days at 100 Hz or 28 h at 1 kHz, and 0.8 GB per column held
// as doubles.
inline constexpr std::size_t kDefaultMaxLogRows = 100'000'000;
// More columns than this is no gyro log (a board logs a few per axis); it bounds the per-column state a header makes.
inline constexpr std::size_t kMaxLogColumns = 4096;

// A bound on the magnitude of a selected column's values: |v| <= max_abs, else InputError naming file:line:column
// and `what` (e.g. "|rate| <= 1e9 deg/h").
struct ValueBound {
  double max_abs = 0.0;
  std::string what;
};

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

  // One bound per selected column (in select()'s order), or none; call after select(), before the first read().
  void bound_values(std::vector<std::optional<ValueBound>> bounds);

  // Fills whole rows of the selected columns, row-major (out[r * selected().size() + c]), at most
  // out.size() / selected().size() rows. Returns the number of rows filled; 0 once the file is exhausted.
  // Throws InputError once the file holds more than max_rows() rows, or a value breaks its bound.
  std::size_t read(std::span<double> out);

  std::size_t max_rows() const { return max_rows_; }
  // Sets the row limit; throws InputError when the format's stated row count (rows_hint) already exceeds it.
  void limit_rows(std::size_t max_rows);

  // The number of rows when the format states it (.npy), for reserving memory; 0 when unknown.
  virtual std::size_t rows_hint() const { return 0; }

  // The file line (.npy: record number) of row `r` of the last block read().
  virtual long line_of(std::size_t r) const { return r < row_lines_.size() ? row_lines_[r] : 0; }

 protected:
  explicit LogReader(std::string path) : path_(std::move(path)) {}
  // The format's read: as read(), without the limits.
  virtual std::size_t read_rows(std::span<double> out) = 0;
  // InputError when a header names more than kMaxLogColumns columns.
  void check_column_count(std::size_t count, long line) const;

  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::size_t> selected_;
  std::vector<long> row_lines_;  // the reader fills it block by block

 private:
  [[noreturn]] void throw_too_many_rows() const;
  std::size_t max_rows_ = kDefaultMaxLogRows;
  std::size_t rows_read_ = 0;
  std::vector<std::optional<ValueBound>> bounds_;
};

// Opens `path` and reads its header. Throws InputError when it cannot be read, is not a regular file, is empty, its
// header is bad, or it states more than max_rows rows.
std::unique_ptr<LogReader> open_log(const std::string& path, std::size_t max_rows = kDefaultMaxLogRows);

// Reads the selected columns of the whole log into memory, column by column (for logs that fit: analyze).
std::vector<std::vector<double>> read_all_columns(LogReader& reader);

}  // namespace foglab
