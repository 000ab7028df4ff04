// .npy logs (NumPy format 1.0, 2.0, 3.0): magic "\x93NUMPY", version, header length (u16, or u32 from 2.0), then a
// Python dict literal {'descr': ..., 'fortran_order': ..., 'shape': ...}, then the records, little-endian.
//   descr '<f8' with shape (n,)      one column "0"
//   descr '<f8' with shape (n, c)    columns "0".."c-1" (C order only)
//   descr [('a', '<f8'), ...]        one column per field (scalar fields only)
// Field types: f8 f4 i8 i4 i2 i1 u8 u4 u2 u1 ('<', '|' or '='; big-endian '>' is refused).
// The header is untrusted: it may be at most kMaxNpyHeaderBytes, its literals nest at most kMaxNpyNesting deep,
// its integers must fit in 63 bits, a 2-D shape at most kMaxLogColumns columns, and the records it states must be
// in the file (checked against the file's size before any field or buffer is made).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "foglab/core/error.hpp"
#include "foglab/core/input_file.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/log_reader_formats.hpp"

namespace foglab {
namespace {

// NumPy writes headers of ~100 bytes padded to 64; version 1.0 caps them at 65535 (a u16), and NumPy's own reader
// refuses more than 10000 bytes by default (max_header_size, because it parses the header with literal_eval).
// 64 KiB takes every header NumPy writes for a log of up to kMaxLogColumns fields.
constexpr std::size_t kMaxNpyHeaderBytes = std::size_t{64} << 10;
// The header needs 3 levels (dict > list of fields > field tuple); the parser recurses per level, so a bound keeps a
// header of nested '(' from overflowing the stack.
constexpr int kMaxNpyNesting = 8;
constexpr std::size_t kReadBytes = std::size_t{4} << 20;

// The subset of Python literals a .npy header uses.
struct PyValue {
  std::variant<std::string, long long, bool, std::vector<PyValue>> v;
};

class PyLiteralParser {
 public:
  PyLiteralParser(std::string_view text, const std::string& path) : s_(text), path_(path) {}

  // Parses the dict into (key, value) pairs.
  std::vector<std::pair<std::string, PyValue>> dict() {
    expect('{');
    std::vector<std::pair<std::string, PyValue>> out;
    for (;;) {
      skip();
      if (peek() == '}') break;
      PyValue key = value(1);
      if (!std::holds_alternative<std::string>(key.v)) fail("dict key is not a string");
      expect(':');
      out.emplace_back(std::get<std::string>(key.v), value(1));
      skip();
      if (peek() == ',') ++i_;
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(located_message(path_, 0, "npy header", what));
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n')) ++i_;
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void expect(char c) {
    skip();
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  PyValue value(int depth) {
    skip();
    const char c = peek();
    if (c == '\'' || c == '"') {
      const std::size_t end = s_.find(c, i_ + 1);
      if (end == std::string_view::npos) fail("unterminated string");
      PyValue out{std::string(s_.substr(i_ + 1, end - i_ - 1))};
      i_ = end + 1;
      return out;
    }
    if (c == '(' || c == '[') {
      if (depth >= kMaxNpyNesting) fail("nested deeper than " + std::to_string(kMaxNpyNesting) + " levels");
      const char close = c == '(' ? ')' : ']';
      ++i_;
      std::vector<PyValue> items;
      for (;;) {
        skip();
        if (peek() == close) break;
        items.push_back(value(depth + 1));
        skip();
        if (peek() == ',') ++i_;
        else if (peek() != close) fail("bad tuple or list");
      }
      ++i_;
      return PyValue{std::move(items)};
    }
    if (s_.substr(i_, 4) == "True") return i_ += 4, PyValue{true};
    if (s_.substr(i_, 5) == "False") return i_ += 5, PyValue{false};
    if (c >= '0' && c <= '9') {
      long long n = 0;
      while (peek() >= '0' && peek() <= '9') {
        const int digit = s_[i_++] - '0';
        if (n > (std::numeric_limits<long long>::max() - digit) / 10) fail("integer too large");
        n = n * 10 + digit;
      }
      if (peek() == 'L') ++i_;
      return PyValue{n};
    }
    fail("unexpected text at offset " + std::to_string(i_));
  }

  std::string_view s_;
  std::size_t i_ = 0;
  const std::string& path_;
};

enum class Kind { kFloat, kSigned, kUnsigned };

struct Field {
  std::string name;
  Kind kind = Kind::kFloat;
  std::size_t size = 8;
  std::size_t offset = 0;
};

Field parse_type(const std::string& code, const std::string& name, const std::string& path) {
  auto bad = [&](const std::string& why) -> InputError {
    return InputError(located_message(path, 0, name.empty() ? "npy header" : name, "dtype '" + code + "' " + why));
  };
  if (code.size() < 3) throw bad("is not supported");
  const char order = code[0];
  const char kind = code[1];
  const std::string digits = code.substr(2);
  if (digits != "1" && digits != "2" && digits != "4" && digits != "8") throw bad("is not supported");
  Field f{name, Kind::kFloat, static_cast<std::size_t>(std::stoi(digits)), 0};
  if (order == '>' && f.size > 1) throw bad("is big-endian (only little-endian .npy is read)");
  if (order != '<' && order != '|' && order != '=' && order != '>') throw bad("has an unknown byte order");
  if (kind == 'f' && (f.size == 4 || f.size == 8)) f.kind = Kind::kFloat;
  else if (kind == 'i') f.kind = Kind::kSigned;
  else if (kind == 'u') f.kind = Kind::kUnsigned;
  else throw bad("is not supported (float, int or uint only)");
  return f;
}

double decode(const unsigned char* p, const Field& f) {
  switch (f.kind) {
    case Kind::kFloat:
      if (f.size == 8) {
        double v;
        std::memcpy(&v, p, 8);
        return v;
      } else {
        float v;
        std::memcpy(&v, p, 4);
        return static_cast<double>(v);
      }
    case Kind::kSigned:
      switch (f.size) {
        case 1: return static_cast<double>(static_cast<std::int8_t>(p[0]));
        case 2: { std::int16_t v; std::memcpy(&v, p, 2); return static_cast<double>(v); }
        case 4: { std::int32_t v; std::memcpy(&v, p, 4); return static_cast<double>(v); }
        default: { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
    case Kind::kUnsigned:
      switch (f.size) {
        case 1: return static_cast<double>(p[0]);
        case 2: { std::uint16_t v; std::memcpy(&v, p, 2); return static_cast<double>(v); }
        case 4: { std::uint32_t v; std::memcpy(&v, p, 4); return static_cast<double>(v); }
        default: { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
  }
  return 0.0;
}

class NpyLogReader final : public LogReader {
 public:
  explicit NpyLogReader(const std::string& path) : LogReader(path) {
    RegularFile rf = open_regular_file(path, "log");
    file_ = std::move(rf.file);
    unsigned char pre[12];
    if (std::fread(pre, 1, 10, file_.get()) != 10 || std::memcmp(pre, "\x93NUMPY", 6) != 0) {
      throw InputError(located_message(path, 0, "", "not a .npy file (bad magic)"));
    }
    const int major = pre[6];
    std::size_t header_len = 0;
    std::size_t prefix = 10;
    if (major == 1) {
      header_len = pre[8] | (std::size_t{pre[9]} << 8);
    } else if (major == 2 || major == 3) {
      if (std::fread(pre + 10, 1, 2, file_.get()) != 2) {
        throw InputError(located_message(path, 0, "", "truncated header"));
      }
      header_len = pre[8] | (std::size_t{pre[9]} << 8) | (std::size_t{pre[10]} << 16) | (std::size_t{pre[11]} << 24);
      prefix = 12;
    } else {
      throw InputError(located_message(path, 0, "", "unsupported .npy version " + std::to_string(major)));
    }
    if (header_len > kMaxNpyHeaderBytes) {
      throw InputError(located_message(path, 0, "npy header", std::to_string(header_len) + " bytes, more than the " +
                                                                   byte_size_text(kMaxNpyHeaderBytes) + " allowed"));
    }
    data_offset_ = prefix + header_len;
    if (rf.size < data_offset_) throw InputError(located_message(path, 0, "", "truncated header"));
    std::string header(header_len, '\0');
    if (std::fread(header.data(), 1, header_len, file_.get()) != header_len) {
      throw InputError(located_message(path, 0, "", "truncated header"));
    }
    parse_header(header, rf.size - data_offset_);
  }
  ~NpyLogReader() override = default;

  std::size_t rows_hint() const override { return rows_; }
  // Record numbers are implicit: the last block began at record block_start_ + 1.
  long line_of(std::size_t r) const override { return static_cast<long>(block_start_ + r + 1); }

  std::size_t read_rows(std::span<double> out) override {
    const std::size_t width = selected_.size();
    // At most kReadBytes of records per fread: the buffer stays small for a wide file (4096 columns x 8 bytes).
    const std::size_t rows =
        std::min({out.size() / width, rows_ - done_, std::max<std::size_t>(1, kReadBytes / record_size_)});
    if (rows == 0) return 0;
    buffer_.resize(rows * record_size_);
    if (std::fread(buffer_.data(), record_size_, rows, file_.get()) != rows) {
      throw InputError(located_message(path_, static_cast<long>(done_ + 1), "", "read error"));
    }
    for (std::size_t r = 0; r < rows; ++r) {
      const unsigned char* rec = buffer_.data() + r * record_size_;
      for (std::size_t c = 0; c < width; ++c) {
        const Field& f = fields_[selected_[c]];
        const double v = decode(rec + f.offset, f);
        if (!std::isfinite(v)) {
          throw InputError(located_message(path_, static_cast<long>(done_ + r + 1), f.name, "not a finite number"));
        }
        out[r * width + c] = v;
      }
    }
    block_start_ = done_;
    done_ += rows;
    return rows;
  }

 private:
  // data_bytes: the bytes after the header. Everything the shape implies is checked against it before the fields
  // are made, so a small file declaring (1, 100000000) costs nothing.
  void parse_header(const std::string& header, std::uint64_t data_bytes) {
    PyLiteralParser parser(header, path_);
    const PyValue* descr = nullptr;
    const PyValue* shape = nullptr;
    bool fortran = false;
    const auto dict = parser.dict();
    for (const auto& [key, value] : dict) {
      if (key == "descr") descr = &value;
      else if (key == "shape") shape = &value;
      else if (key == "fortran_order") fortran = std::holds_alternative<bool>(value.v) && std::get<bool>(value.v);
    }
    auto fail = [&](const std::string& what) { return InputError(located_message(path_, 0, "npy header", what)); };
    if (!descr || !shape || !std::holds_alternative<std::vector<PyValue>>(shape->v)) throw fail("no descr or shape");
    std::vector<std::uint64_t> dims;  // the parser's integers are non-negative and below 2^63
    for (const PyValue& d : std::get<std::vector<PyValue>>(shape->v)) {
      if (!std::holds_alternative<long long>(d.v)) throw fail("bad shape");
      dims.push_back(static_cast<std::uint64_t>(std::get<long long>(d.v)));
    }
    if (dims.empty()) throw fail("a 0-d array holds no log");
    std::vector<Field> fields;
    if (std::holds_alternative<std::string>(descr->v)) {
      const Field f = parse_type(std::get<std::string>(descr->v), "", path_);
      if (dims.size() > 2) throw fail("a plain array must be 1-D or 2-D");
      if (dims.size() == 2 && fortran && dims[1] > 1) throw fail("fortran_order arrays are not supported");
      const std::uint64_t width = dims.size() == 2 ? dims[1] : 1;
      check_column_count(width, 0);
      if (width == 0) throw fail("no columns");
      record_size_ = static_cast<std::size_t>(width) * f.size;  // <= kMaxLogColumns * 8
      check_records(dims[0], data_bytes);
      for (std::size_t c = 0; c < width; ++c) fields.push_back({std::to_string(c), f.kind, f.size, c * f.size});
    } else if (std::holds_alternative<std::vector<PyValue>>(descr->v)) {
      if (dims.size() != 1) throw fail("a structured array must be 1-D");
      const auto& items = std::get<std::vector<PyValue>>(descr->v);
      check_column_count(items.size(), 0);
      std::size_t offset = 0;
      for (const PyValue& item : items) {
        const auto* tuple = std::get_if<std::vector<PyValue>>(&item.v);
        if (!tuple || tuple->size() != 2 || !std::holds_alternative<std::string>((*tuple)[0].v) ||
            !std::holds_alternative<std::string>((*tuple)[1].v)) {
          throw fail("only scalar fields ('name', 'type') are supported");
        }
        Field f = parse_type(std::get<std::string>((*tuple)[1].v), std::get<std::string>((*tuple)[0].v), path_);
        f.offset = offset;
        offset += f.size;
        fields.push_back(f);
      }
      if (fields.empty()) throw fail("no columns");
      record_size_ = offset;
      check_records(dims[0], data_bytes);
    } else {
      throw fail("bad descr");
    }
    rows_ = static_cast<std::size_t>(dims[0]);
    fields_ = std::move(fields);
    for (const Field& f : fields_) columns_.push_back(f.name);
  }

  // The shape's row count against the records the file holds: a division, so no product can wrap.
  void check_records(std::uint64_t rows, std::uint64_t data_bytes) const {
    if (rows == 0) throw InputError(located_message(path_, 0, "", "no data rows (the array is empty)"));
    const std::uint64_t held = data_bytes / record_size_;
    if (rows > held) {
      throw InputError(located_message(path_, 0, "", "truncated: the header promises " + std::to_string(rows) +
                                                         " records of " + std::to_string(record_size_) +
                                                         " bytes, the file holds " + std::to_string(held)));
    }
  }

  FilePtr file_;
  std::vector<Field> fields_;
  std::size_t record_size_ = 0;
  std::size_t data_offset_ = 0;
  std::size_t rows_ = 0;
  std::size_t done_ = 0;
  std::size_t block_start_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<LogReader> open_npy_log(const std::string& path) { return std::make_unique<NpyLogReader>(path); }

}  // namespace foglab
