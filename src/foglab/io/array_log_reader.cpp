#include "foglab/io/array_log_reader.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "foglab/core/error.hpp"

namespace foglab {

ArrayLogReader::ArrayLogReader(std::string source, std::vector<ArrayColumn> columns)
    : LogReader(std::move(source)), data_(std::move(columns)) {
  if (data_.empty()) throw InputError(path_ + ": no columns");
  check_column_count(data_.size(), 0);
  rows_ = data_.front().count;
  std::set<std::string> names;
  for (const ArrayColumn& c : data_) {
    if (c.count != rows_) {
      throw InputError(fmt::format("{}: column '{}' has {} rows, column '{}' {}", path_, c.name, c.count,
                                   data_.front().name, rows_));
    }
    if (!names.insert(c.name).second) throw InputError(path_ + ": two columns named '" + c.name + "'");
    columns_.push_back(c.name);
  }
}

std::size_t ArrayLogReader::read_rows(std::span<double> out) {
  const std::size_t width = selected_.size();
  const std::size_t rows = std::min(out.size() / width, rows_ - next_);
  row_lines_.resize(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = next_ + r;
    row_lines_[r] = static_cast<long>(i + 1);
    for (std::size_t c = 0; c < width; ++c) {
      const ArrayColumn& col = data_[selected_[c]];
      const double v = col.values[i * col.stride];
      if (!std::isfinite(v)) {
        throw InputError(located_message(path_, static_cast<long>(i + 1), col.name, "not a finite number"));
      }
      out[r * width + c] = v;
    }
  }
  next_ += rows;
  return rows;
}

}  // namespace foglab
