// Delimited text logs: CSV, TSV, and plain whitespace- or comma-separated numbers with '#' comments.
// The delimiter is decided once, from the first row: a tab (or a .tsv file) -> tab, else a comma -> comma, else runs
// of blanks. Comma and tab split exactly (an empty field is an error when its column is read); blanks split on runs.
#include <filesystem>
#include <string>
#include <vector>

#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/line_source.hpp"
#include "foglab/io/log_reader_formats.hpp"

namespace foglab {
namespace {

enum class Delimiter { kComma, kTab, kBlanks };

bool skippable(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  return i == line.size() || line[i] == '#';
}

// Calls f(index, field) for each field of `line`; returns the number of fields.
template <class F>
std::size_t for_each_field(std::string_view line, Delimiter d, F&& f) {
  std::size_t index = 0;
  if (d == Delimiter::kBlanks) {
    std::size_t i = 0;
    const std::size_t n = line.size();
    for (;;) {
      while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i == n) break;
      const std::size_t start = i;
      while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
      f(index++, line.substr(start, i - start));
    }
    return index;
  }
  const char sep = d == Delimiter::kComma ? ',' : '\t';
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = line.find(sep, start);
    if (pos == std::string_view::npos) {
      f(index++, line.substr(start));
      return index;
    }
    f(index++, line.substr(start, pos - start));
    start = pos + 1;
  }
}

std::string trim_name(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return std::string(s);
}

class DelimitedLogReader final : public LogReader {
 public:
  explicit DelimitedLogReader(const std::string& path) : LogReader(path), lines_(path) {
    std::string_view first;
    bool found = false;
    while (lines_.next(first)) {
      if (!skippable(first)) {
        found = true;
        break;
      }
    }
    if (!found) throw InputError(located_message(path, 0, "", "no data rows (empty file or only comments)"));
    const bool tsv = std::filesystem::path(path).extension() == ".tsv";
    if (tsv || first.find('\t') != std::string_view::npos) delimiter_ = Delimiter::kTab;
    else if (first.find(',') != std::string_view::npos) delimiter_ = Delimiter::kComma;
    else delimiter_ = Delimiter::kBlanks;
    bool numeric = true;
    std::vector<std::string> names;
    for_each_field(first, delimiter_, [&](std::size_t, std::string_view field) {
      names.push_back(trim_name(field));
      try {
        parse_log_number(field, path, 0, "");
      } catch (const InputError&) {
        numeric = false;
      }
    });
    check_column_count(names.size(), lines_.line_number());
    if (numeric) {
      for (std::size_t i = 0; i < names.size(); ++i) columns_.push_back(std::to_string(i));
      headerless_ = true;
      lines_.unread();  // the first row is data
    } else {
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i].empty()) {
          throw InputError(located_message(path, lines_.line_number(), "header",
                                           "column " + std::to_string(i) + " has no name"));
        }
        for (std::size_t j = 0; j < i; ++j) {
          if (names[j] == names[i]) {
            throw InputError(located_message(path, lines_.line_number(), "header",
                                             "column name " + quote_input(names[i]) + " appears twice"));
          }
        }
      }
      columns_ = std::move(names);
    }
    wanted_.assign(columns_.size(), 0);
    values_.assign(columns_.size(), 0.0);
  }

  std::size_t read_rows(std::span<double> out) override {
    if (wanted_once_ == false) {
      for (std::size_t c : selected_) wanted_[c] = 1;
      wanted_once_ = true;
    }
    const std::size_t width = selected_.size();
    const std::size_t capacity = out.size() / width;
    row_lines_.clear();
    std::size_t rows = 0;
    while (rows < capacity) {
      std::string_view line;
      if (!lines_.next(line)) break;
      const long number = lines_.line_number();
      if (skippable(line)) continue;
      parse_row(line, number);
      for (std::size_t c = 0; c < width; ++c) out[rows * width + c] = values_[selected_[c]];
      row_lines_.push_back(number);
      ++rows;
    }
    return rows;
  }

 private:
  void parse_row(std::string_view line, long number) {
    const std::size_t expected = columns_.size();
    const std::size_t count = for_each_field(line, delimiter_, [&](std::size_t i, std::string_view field) {
      if (i < expected && wanted_[i]) values_[i] = parse_log_number(field, path_, number, columns_[i]);
    });
    if (count != expected) {
      throw InputError(located_message(path_, number, "",
                                       "ragged row: " + std::to_string(count) + " fields where the " +
                                           (headerless_ ? "first row has " : "header has ") +
                                           std::to_string(expected)));
    }
  }

  LineSource lines_;
  Delimiter delimiter_ = Delimiter::kComma;
  bool headerless_ = false;  // columns named by index, the first row being data
  std::vector<char> wanted_;
  std::vector<double> values_;
  bool wanted_once_ = false;
};

}  // namespace

std::unique_ptr<LogReader> open_delimited_log(const std::string& path) {
  return std::make_unique<DelimitedLogReader>(path);
}

}  // namespace foglab
