// A log the caller holds in memory (the Python package's numpy arrays), read as a log file is (io/log_reader.hpp):
// named columns of doubles, each a pointer, a length and a stride, all of one length. The same selection, row limit
// and value bounds apply, and every value must be finite; a bad value is an InputError "<source>:<row>: <column>:
// ..." with 1-based row numbers where a file names its line. The reader does not own the memory: the columns must
// outlive it.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "foglab/io/log_reader.hpp"

namespace foglab {

struct ArrayColumn {
  std::string name;
  const double* values = nullptr;
  std::size_t count = 0;
  std::size_t stride = 1;  // in doubles: values[0], values[stride], ...
};

class ArrayLogReader final : public LogReader {
 public:
  // InputError for no column, columns of different lengths, or two columns of one name.
  ArrayLogReader(std::string source, std::vector<ArrayColumn> columns);
  std::size_t rows_hint() const override { return rows_; }

 protected:
  std::size_t read_rows(std::span<double> out) override;

 private:
  std::vector<ArrayColumn> data_;
  std::size_t rows_ = 0;
  std::size_t next_ = 0;
};

}  // namespace foglab
