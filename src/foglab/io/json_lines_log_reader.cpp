// JSON Lines logs: one flat JSON object per line (blank lines skipped). The columns are the keys of the first object
// whose values are numbers, in file order; every later line must hold each selected key as a finite number.
// Each line goes through nlohmann's parser (about 40 MB/s here, plenty for logs of IMU rate).
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/line_source.hpp"
#include "foglab/io/log_reader_formats.hpp"

namespace foglab {
namespace {

bool blank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

// A non-number as a message shows it: a scalar quoted, an array or object by its type only (dump() recurses, and a
// line of 500000 '[' would overflow the stack).
std::string shown(const nlohmann::ordered_json& v) {
  if (v.is_primitive()) return quote_input(v.dump());
  return std::string(v.is_array() ? "an array" : "an object");
}

class JsonLinesLogReader final : public LogReader {
 public:
  explicit JsonLinesLogReader(const std::string& path) : LogReader(path), lines_(path) {
    std::string_view first;
    bool found = false;
    while (lines_.next(first)) {
      if (!blank(first)) {
        found = true;
        break;
      }
    }
    if (!found) throw InputError(located_message(path, 0, "", "no data rows (empty file)"));
    const long number = lines_.line_number();
    const nlohmann::ordered_json j = parse(first, number);
    for (const auto& [key, value] : j.items()) {
      if (value.is_number()) columns_.push_back(key);
    }
    check_column_count(columns_.size(), number);
    if (columns_.empty()) throw InputError(located_message(path, number, "", "the first object has no numeric field"));
    lines_.unread();  // the first object is data too
  }

  std::size_t read_rows(std::span<double> out) override {
    const std::size_t width = selected_.size();
    const std::size_t capacity = out.size() / width;
    row_lines_.clear();
    std::size_t rows = 0;
    while (rows < capacity) {
      std::string_view line;
      if (!lines_.next(line)) break;
      const long number = lines_.line_number();
      if (blank(line)) continue;
      const nlohmann::ordered_json j = parse(line, number);
      for (std::size_t c = 0; c < width; ++c) {
        const std::string& key = columns_[selected_[c]];
        const auto it = j.find(key);
        if (it == j.end()) throw InputError(located_message(path_, number, key, "missing"));
        if (!it->is_number()) throw InputError(located_message(path_, number, key, "not a number: " + shown(*it)));
        const double v = it->get<double>();
        if (!std::isfinite(v)) throw InputError(located_message(path_, number, key, "not a finite number"));
        out[rows * width + c] = v;
      }
      row_lines_.push_back(number);
      ++rows;
    }
    return rows;
  }

 private:
  // An ordered_json object finds its keys by linear search, so an object of n keys costs n^2 / 2 comparisons to
  // build: the parse stops at the first key beyond kMaxLogColumns of the top-level object (depth 1), before that.
  nlohmann::ordered_json parse(std::string_view line, long number) const {
    std::size_t keys = 0;
    const auto count_keys = [&](int depth, nlohmann::ordered_json::parse_event_t event, nlohmann::ordered_json&) {
      if (event == nlohmann::ordered_json::parse_event_t::key && depth == 1 && ++keys > kMaxLogColumns) {
        throw InputError(located_message(path_, number, "",
                                         "more than " + std::to_string(kMaxLogColumns) + " keys, the columns a log may have"));
      }
      return true;
    };
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(line, count_keys, false);
    if (j.is_discarded()) {
      throw InputError(located_message(path_, number, "",
                                       lines_.last_line_unterminated() ? "truncated JSON (the file ends inside it)"
                                                                       : "invalid JSON"));
    }
    if (!j.is_object()) throw InputError(located_message(path_, number, "", "not a JSON object"));
    return j;
  }

  LineSource lines_;
};

}  // namespace

std::unique_ptr<LogReader> open_json_lines_log(const std::string& path) {
  return std::make_unique<JsonLinesLogReader>(path);
}

}  // namespace foglab
