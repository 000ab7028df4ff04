// The log readers (io/log_reader.hpp): each format's columns and values, and the rejection corpus: every bad input
// is an InputError whose message names the file, the line and (where there is one) the column.
#include "foglab/io/log_reader.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "foglab/io/timestamp_check.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

using testing::TempDir;

std::vector<std::vector<double>> read_columns(const std::string& path, const std::vector<std::string>& names) {
  auto r = open_log(path);
  std::vector<std::size_t> idx;
  for (const auto& n : names) idx.push_back(r->column_index(n, "--col"));
  r->select(idx);
  return read_all_columns(*r);
}

// The message of the InputError that reading all of `path` throws ("" if none).
std::string read_error(const std::string& path, const std::vector<std::string>& names) {
  try {
    read_columns(path, names);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LogReader, CsvWithHeaderByNameAndIndex) {
  TempDir d;
  const auto p = d.write("a.csv", "time_s,rate_deg_per_h\n0,1.5\n0.01, -2e-3\n\n0.02,+3\n");
  auto r = open_log(p);
  ASSERT_EQ(r->columns().size(), 2u);
  EXPECT_EQ(r->columns()[1], "rate_deg_per_h");
  EXPECT_EQ(r->column_index("1", "--c"), 1u);
  const auto c = read_columns(p, {"rate_deg_per_h", "0"});
  ASSERT_EQ(c[0].size(), 3u);
  EXPECT_DOUBLE_EQ(c[0][1], -2e-3);
  EXPECT_DOUBLE_EQ(c[0][2], 3.0);
  EXPECT_DOUBLE_EQ(c[1][2], 0.02);
}

TEST(LogReader, TsvAndCrLf) {
  TempDir d;
  const auto p = d.write("a.tsv", "t\tw\r\n1\t2\r\n3\t4\r\n");
  const auto c = read_columns(p, {"w"});
  ASSERT_EQ(c[0].size(), 2u);
  EXPECT_DOUBLE_EQ(c[0][1], 4.0);
}

TEST(LogReader, HeaderlessWhitespaceWithComments) {
  TempDir d;
  const auto p = d.write("a.txt", "# a comment\n  # another\n1.0   2.0\n\n3.0\t4.0\n# end\n");
  auto r = open_log(p);
  EXPECT_EQ(r->columns(), (std::vector<std::string>{"0", "1"}));
  const auto c = read_columns(p, {"1"});
  EXPECT_EQ(c[0], (std::vector<double>{2.0, 4.0}));
}

TEST(LogReader, HeaderlessCommaSingleColumn) {
  TempDir d;
  EXPECT_EQ(read_columns(d.write("a.txt", "#x\n5\n6\n7"), {"0"})[0], (std::vector<double>{5, 6, 7}));
  EXPECT_EQ(read_columns(d.write("b.csv", "1,2\n3,4\n"), {"0"})[0], (std::vector<double>{1, 3}));
}

TEST(LogReader, LongFileCrossesChunks) {
  TempDir d;
  std::string text = "i,v\n";
  for (int i = 0; i < 200000; ++i) text += std::to_string(i) + "," + std::to_string(i * 0.5) + "\n";
  const auto c = read_columns(d.write("big.csv", text), {"v", "i"});
  ASSERT_EQ(c[0].size(), 200000u);
  for (std::size_t i = 0; i < c[0].size(); ++i) ASSERT_DOUBLE_EQ(c[0][i], 0.5 * c[1][i]);
}

TEST(LogReader, JsonLines) {
  TempDir d;
  const auto p = d.write("a.jsonl", "{\"msg\":\"x\",\"t\":1.5,\"w\":-2}\n\n{\"t\":2.5,\"w\":3e-1,\"msg\":\"y\"}\n");
  auto r = open_log(p);
  EXPECT_EQ(r->columns(), (std::vector<std::string>{"t", "w"}));
  const auto c = read_columns(p, {"w", "t"});
  EXPECT_EQ(c[0], (std::vector<double>{-2.0, 0.3}));
  EXPECT_EQ(c[1], (std::vector<double>{1.5, 2.5}));
}

std::string npy(const std::string& dict, const void* data, std::size_t bytes) {
  std::string header = dict;
  const std::size_t total = 10 + header.size() + 1;
  header.append(((total + 63) / 64) * 64 - total, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  out.append(static_cast<const char*>(data), bytes);
  return out;
}

TEST(LogReader, NpyPlainAndStructured) {
  TempDir d;
  const double plain[] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  auto p = d.write("a.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (3, 2), }", plain, sizeof plain));
  EXPECT_EQ(read_columns(p, {"1"})[0], (std::vector<double>{2, 4, 6}));
  p = d.write("b.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (6,), }", plain, sizeof plain));
  EXPECT_EQ(read_columns(p, {"0"})[0].size(), 6u);
  const float f[] = {1.5f, -2.5f};
  p = d.write("c.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }", f, sizeof f));
  EXPECT_EQ(read_columns(p, {"0"})[0], (std::vector<double>{1.5, -2.5}));
  struct Rec {
    double t;
    std::int64_t n;
    float w;
  } __attribute__((packed));
  const Rec recs[] = {{0.5, 7, 1.25f}, {1.5, -3, 2.5f}};
  p = d.write("d.npy", npy("{'descr': [('t', '<f8'), ('n', '<i8'), ('w', '<f4')], 'fortran_order': False, "
                           "'shape': (2,), }",
                           recs, sizeof recs));
  const auto c = read_columns(p, {"w", "n", "t"});
  EXPECT_EQ(c[0], (std::vector<double>{1.25, 2.5}));
  EXPECT_EQ(c[1], (std::vector<double>{7, -3}));
  EXPECT_EQ(c[2], (std::vector<double>{0.5, 1.5}));
}

// The rejection corpus. Each case: file name, content, columns read, and the fragments the message must hold.
struct Bad {
  const char* name;
  std::string text;
  std::vector<std::string> columns;
  std::vector<std::string> must_say;
};

TEST(LogReader, RejectionCorpusNamesFileLineAndColumn) {
  TempDir d;
  const double nan = std::nan("");
  const double inf = HUGE_VAL;
  const double with_nan[] = {1.0, nan};
  const std::vector<Bad> corpus = {
      {"num.csv", "t,w\n0,1\n1,abc\n", {"w"}, {"num.csv:3:", "w:", "'abc' is not a number"}},
      {"trail.csv", "t,w\n0,1x\n", {"w"}, {"trail.csv:2:", "w:", "not a number"}},
      {"nan.csv", "t,w\n0,1\n1,nan\n", {"w"}, {"nan.csv:3:", "w:", "not a finite"}},
      {"inf.csv", "t,w\n0,inf\n", {"w"}, {"inf.csv:2:", "w:", "not a finite"}},
      {"ninf.txt", "0 1\n1 -Infinity\n", {"1"}, {"ninf.txt:2:", "1:", "not a finite"}},
      {"huge.csv", "t,w\n0,1e999\n", {"w"}, {"huge.csv:2:", "w:", "not a finite"}},
      {"empty.csv", "t,w\n0,\n", {"w"}, {"empty.csv:2:", "w:", "empty field"}},
      {"ragged.csv", "t,w\n0,1\n1,2,3\n", {"w"}, {"ragged.csv:3:", "ragged row", "3 fields"}},
      {"short.csv", "t,w\n0,1\n1\n", {"t"}, {"short.csv:3:", "ragged"}},
      {"ragged.txt", "#c\n1 2\n3\n", {"0"}, {"ragged.txt:3:", "ragged"}},
      {"nothing.csv", "", {"w"}, {"nothing.csv", "empty file"}},
      {"comments.txt", "# only\n#comments\n\n", {"0"}, {"comments.txt", "no data rows"}},
      {"unknown.csv", "t,w\n0,1\n", {"rate"}, {"unknown.csv", "--col", "no column 'rate'", "t, w"}},
      {"index.csv", "t,w\n0,1\n", {"2"}, {"index.csv", "no column '2'"}},
      {"dup.csv", "t,t\n0,1\n", {"t"}, {"dup.csv:1:", "twice"}},
      {"trunc.jsonl", "{\"t\":0,\"w\":1}\n{\"t\":1,\"w\":", {"w"}, {"trunc.jsonl:2:", "truncated JSON"}},
      {"bad.jsonl", "{\"t\":0,\"w\":1}\n{\"t\":1 \"w\":2}\n{\"t\":2,\"w\":3}\n", {"w"}, {"bad.jsonl:2:", "invalid JSON"}},
      {"miss.jsonl", "{\"t\":0,\"w\":1}\n{\"t\":1}\n", {"w"}, {"miss.jsonl:2:", "w:", "missing"}},
      {"str.jsonl", "{\"t\":0,\"w\":1}\n{\"t\":1,\"w\":\"NaN\"}\n", {"w"}, {"str.jsonl:2:", "w:", "not a number"}},
      {"arr.jsonl", "{\"t\":0,\"w\":1}\n[1,2]\n", {"w"}, {"arr.jsonl:2:", "not a JSON object"}},
      {"inf.jsonl", "{\"t\":0,\"w\":1}\n{\"t\":1,\"w\":1e400}\n", {"w"}, {"inf.jsonl:2:"}},
      {"nan.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", with_nan, sizeof with_nan),
       {"0"},
       {"nan.npy:2:", "0:", "not a finite"}},
      {"inf.npy", npy("{'descr': [('w', '<f8')], 'fortran_order': False, 'shape': (1,), }", &inf, sizeof inf),
       {"w"},
       {"inf.npy:1:", "w:", "not a finite"}},
      {"trunc.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (5,), }", with_nan, 8),
       {"0"},
       {"trunc.npy", "truncated"}},
      {"be.npy", npy("{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }", with_nan, 8),
       {"0"},
       {"be.npy", "big-endian"}},
      {"magic.npy", "not numpy at all", {"0"}, {"magic.npy", "bad magic"}},
  };
  for (const Bad& b : corpus) {
    const std::string path = d.write(b.name, b.text);
    const std::string msg = read_error(path, b.columns);
    ASSERT_FALSE(msg.empty()) << b.name << " was accepted";
    for (const auto& part : b.must_say) EXPECT_NE(msg.find(part), std::string::npos) << b.name << ": " << msg;
  }
}

TEST(LogReader, MissingFile) {
  EXPECT_THROW(open_log("/nonexistent/foglab/x.csv"), InputError);
}

TEST(TimestampCheck, NonMonotonicTimeNamesTheLine) {
  TimestampCheck c("log.csv", "time_s");
  c.add(0.0, 2);
  c.add(0.1, 3);
  try {
    c.add(0.1, 4);
    FAIL() << "repeated time accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("log.csv:4: time_s: time is not increasing"), std::string::npos) << e.what();
  }
}

TEST(TimestampCheck, JitterAndGaps) {
  TimestampCheck c("log.csv", "t");
  // 0.01 s nominal, alternate +-0.002 s of jitter (does not accumulate), and one lost run of 4 samples.
  double t = 0.0;
  long line = 1;
  for (int i = 0; i < 3000; ++i) {
    if (i == 2000) t += 0.04;
    c.add(t + (i % 2 ? 0.002 : -0.002), line++);
    t += 0.01;
  }
  const TimestampReport r = c.report();
  EXPECT_EQ(r.samples, 3000);
  EXPECT_EQ(r.gaps, 1);
  EXPECT_EQ(r.first_gap_line, 2001);
  EXPECT_NEAR(r.largest_gap_s, 0.05 - 0.004, 1e-12);
  EXPECT_NEAR(r.reference_interval_s, 0.014, 1e-12);  // the median of alternating 0.006 and 0.014 (even count: upper)
  EXPECT_GT(r.jitter_rms_s, 0.003);
}

}  // namespace
}  // namespace foglab
