#include "foglab/io/log_reader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "foglab/core/error.hpp"
#include "foglab/core/input_file.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/log_reader_formats.hpp"

namespace foglab {

std::size_t LogReader::column_index(std::string_view name_or_index, const std::string& option) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name_or_index) return i;
  }
  std::size_t index = 0;
  const char* end = name_or_index.data() + name_or_index.size();
  auto [ptr, ec] = std::from_chars(name_or_index.data(), end, index);
  if (ec == std::errc() && ptr == end && !name_or_index.empty()) {
    if (index < columns_.size()) return index;
  }
  std::string known;
  for (std::size_t i = 0; i < columns_.size() && i < 20; ++i) known += (i ? ", " : "") + columns_[i];
  if (columns_.size() > 20) known += ", ...";
  throw InputError(
      located_message(path_, 0, option, "no column " + quote_input(name_or_index) + " (columns: " + known + ")"));
}

void LogReader::check_column_count(std::size_t count, long line) const {
  if (count > kMaxLogColumns) {
    throw InputError(located_message(path_, line, "", std::to_string(count) + " columns, more than the " +
                                                          std::to_string(kMaxLogColumns) + " a log may have"));
  }
}

void LogReader::bound_values(std::vector<std::optional<ValueBound>> bounds) {
  FOGLAB_CHECK(bounds.empty() || bounds.size() == selected_.size(), "one bound per selected column");
  bounds_ = std::move(bounds);
}

void LogReader::throw_too_many_rows() const {
  throw InputError(located_message(path_, 0, "", "more than " + std::to_string(max_rows_) +
                                                     " rows, the limit for a log (--max-rows raises it)"));
}

void LogReader::limit_rows(std::size_t max_rows) {
  max_rows_ = max_rows;
  if (rows_hint() > max_rows_) throw_too_many_rows();
}

std::size_t LogReader::read(std::span<double> out) {
  const std::size_t width = selected_.size();
  FOGLAB_CHECK(width > 0, "select columns before read()");
  // One row beyond the limit is asked for, so that a file of exactly max_rows rows passes and one more fails.
  const std::size_t capacity = out.size() / width;
  const std::size_t left = max_rows_ - rows_read_;
  const std::size_t ask = left >= capacity ? capacity : left + 1;
  const std::size_t rows = read_rows(out.first(ask * width));
  rows_read_ += rows;
  if (rows_read_ > max_rows_) throw_too_many_rows();
  if (!bounds_.empty()) {
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < width; ++c) {
        const double v = out[r * width + c];
        if (bounds_[c] && !(std::abs(v) <= bounds_[c]->max_abs)) {
          throw InputError(located_message(path_, line_of(r), columns_[selected_[c]],
                                           fmt::format("{:g} is out of range: {}", v, bounds_[c]->what)));
        }
      }
    }
  }
  return rows;
}

void LogReader::select(std::vector<std::size_t> indices) {
  for (std::size_t i : indices) FOGLAB_CHECK(i < columns_.size(), "selected column out of range");
  FOGLAB_CHECK(!indices.empty(), "select at least one column");
  selected_ = std::move(indices);
}

double parse_log_number(std::string_view text, const std::string& path, long line, const std::string& column) {
  std::string_view t = text;
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
  if (t.size() > 1 && t.front() == '+' && t[1] != '-') t.remove_prefix(1);
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty()) throw InputError(located_message(path, line, column, "empty field"));
  if (ptr != t.data() + t.size() || ec == std::errc::invalid_argument) {
    throw InputError(located_message(path, line, column, quote_input(t) + " is not a number"));
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
    throw InputError(located_message(path, line, column, quote_input(t) + " is not a finite number"));
  }
  return value;
}

std::unique_ptr<LogReader> open_log(const std::string& path, std::size_t max_rows) {
  // The readers open it again; this first look gives the one-line refusal of a folder, device, FIFO or empty file.
  if (open_regular_file(path, "log").size == 0) throw InputError(located_message(path, 0, "", "empty file"));
  const std::string ext = std::filesystem::path(path).extension().string();
  std::unique_ptr<LogReader> reader;
  if (ext == ".npy") reader = open_npy_log(path);
  else if (ext == ".jsonl" || ext == ".ndjson") reader = open_json_lines_log(path);
  else reader = open_delimited_log(path);
  reader->limit_rows(max_rows);
  return reader;
}

std::vector<std::vector<double>> read_all_columns(LogReader& reader) {
  const std::size_t width = reader.selected().size();
  std::vector<std::vector<double>> out(width);
  std::vector<double> block(width * 8192);
  while (const std::size_t rows = reader.read(block)) {
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < width; ++c) out[c].push_back(block[r * width + c]);
    }
  }
  return out;
}

}  // namespace foglab
