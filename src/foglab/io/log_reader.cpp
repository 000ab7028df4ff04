#include "foglab/io/log_reader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>

#include "foglab/core/error.hpp"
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
  throw InputError(located_message(path_, 0, option,
                                   "no column '" + std::string(name_or_index) + "' (columns: " + known + ")"));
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
    throw InputError(located_message(path, line, column, "'" + std::string(t) + "' is not a number"));
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
    throw InputError(located_message(path, line, column, "'" + std::string(t) + "' is not a finite number"));
  }
  return value;
}

std::unique_ptr<LogReader> open_log(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(located_message(path, 0, "", "no such file (or not a regular file)"));
  }
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(located_message(path, 0, "", "empty file"));
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".npy") return open_npy_log(path);
  if (ext == ".jsonl" || ext == ".ndjson") return open_json_lines_log(path);
  return open_delimited_log(path);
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
