#include "foglab/io/trace_writer.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "foglab/core/error.hpp"
#include "foglab/io/atomic_file.hpp"

namespace foglab {
namespace {

class CsvTraceWriter final : public TraceWriter {
 public:
  CsvTraceWriter(const std::string& path, std::vector<TraceColumn> columns)
      : file_(path), columns_(std::move(columns)) {
    std::string header;
    for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i].name;
    file_.write(header + "\n");
  }
  void write_row(std::span<const double> values) override {
    FOGLAB_CHECK(values.size() == columns_.size(), "trace row width");
    line_.clear();
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i) line_ += ',';
      if (columns_[i].integer) fmt::format_to(std::back_inserter(line_), "{}", static_cast<std::int64_t>(values[i]));
      else fmt::format_to(std::back_inserter(line_), "{:.17g}", values[i]);
    }
    line_ += '\n';
    file_.write(line_);
  }
  void close() override { file_.commit(); }

 private:
  AtomicFile file_;
  std::vector<TraceColumn> columns_;
  std::string line_;
};

class NpyTraceWriter final : public TraceWriter {
 public:
  NpyTraceWriter(const std::string& path, std::vector<TraceColumn> columns)
      : file_(path), columns_(std::move(columns)) {
    file_.write(header(0));
    row_.resize(columns_.size() * 8);
  }
  void write_row(std::span<const double> values) override {
    FOGLAB_CHECK(values.size() == columns_.size(), "trace row width");
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (columns_[i].integer) {
        const auto v = static_cast<std::int64_t>(values[i]);
        std::memcpy(row_.data() + 8 * i, &v, 8);
      } else {
        std::memcpy(row_.data() + 8 * i, &values[i], 8);
      }
    }
    file_.write(row_.data(), row_.size());
    ++rows_;
  }
  void close() override {
    file_.write_at(0, header(rows_));
    file_.commit();
  }

 private:
  // Magic, version 1.0, header length, then the dict padded with spaces to a 64-byte multiple. The row count is
  // printed 20 wide, so the header keeps its length when it is patched in place at close().
  std::string header(std::uint64_t rows) const {
    std::string dict = "{'descr': [";
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      dict += fmt::format("{}('{}', '{}')", i ? ", " : "", columns_[i].name, columns_[i].integer ? "<i8" : "<f8");
    }
    dict += fmt::format("], 'fortran_order': False, 'shape': ({:>20},), }}", rows);
    const std::size_t preamble = 10;
    std::size_t total = preamble + dict.size() + 1;
    const std::size_t padded = ((total + 63) / 64) * 64;
    dict.append(padded - total, ' ');
    dict += '\n';
    std::string out("\x93NUMPY\x01\x00", 8);
    const auto len = static_cast<std::uint16_t>(dict.size());
    out += static_cast<char>(len & 0xff);
    out += static_cast<char>(len >> 8);
    out += dict;
    return out;
  }

  AtomicFile file_;
  std::vector<TraceColumn> columns_;
  std::vector<char> row_;
  std::uint64_t rows_ = 0;
};

}  // namespace

std::string trace_extension_problem(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv" || ext == ".npy") return "";
  return "unsupported extension '" + ext + "' (use .csv or .npy)";
}

std::unique_ptr<TraceWriter> make_trace_writer(const std::string& path, std::vector<TraceColumn> columns) {
  const std::string problem = trace_extension_problem(path);
  if (!problem.empty()) throw InputError("--out: " + path + ": " + problem);
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") return std::make_unique<CsvTraceWriter>(path, std::move(columns));
  return std::make_unique<NpyTraceWriter>(path, std::move(columns));
}

}  // namespace foglab
