// Hostile logs (issue 11): every one is a single InputError naming the file (and line/column where there is one),
// found before anything is allocated for what a header claims; no crash, no hang, no unbounded memory.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/line_source.hpp"
#include "foglab/io/log_reader.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

using testing::TempDir;

// A .npy file: magic, version 1.0 (or 2.0 when the header needs more than a u16), the dict padded to 64, `data`.
std::string npy(const std::string& dict, const std::string& data, int major = 1) {
  const std::size_t prefix = major == 1 ? 10 : 12;
  std::string header = dict;
  while ((prefix + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  const auto n = static_cast<std::uint32_t>(header.size());
  out += static_cast<char>(n & 0xFF);
  out += static_cast<char>((n >> 8) & 0xFF);
  if (major != 1) {
    out += static_cast<char>((n >> 16) & 0xFF);
    out += static_cast<char>((n >> 24) & 0xFF);
  }
  return out + header + data;
}

std::string f8(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
  return out;
}

// The message of the InputError that opening and reading all of `path` (its first column) throws; "" if none.
std::string error_of(const std::string& path, std::size_t max_rows = kDefaultMaxLogRows) {
  try {
    auto r = open_log(path, max_rows);
    r->select({0});
    read_all_columns(*r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HostileNpy, ShapeDigitsBeyond63BitsAreRefused) {
  TempDir d;
  const auto p = d.write("big.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999999999999,), }",
                                        f8({1.0})));
  const std::string m = error_of(p);
  EXPECT_NE(m.find(p + ": npy header: integer too large"), std::string::npos) << m;
}

// rows x record size would wrap (2^62 x 32 bytes): the shape is checked by division against the file's size.
TEST(HostileNpy, RowsTimesRecordSizeCannotWrap) {
  TempDir d;
  const auto p = d.write(
      "wrap.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (4611686018427387904, 4), }", f8({1, 2, 3, 4})));
  const std::string m = error_of(p, std::numeric_limits<std::size_t>::max());
  EXPECT_NE(m.find(p + ": truncated: the header promises 4611686018427387904 records of 32 bytes, the file holds 1"),
            std::string::npos)
      << m;
}

// A 1 kB file declaring 1e8 columns: refused by its column count, before any field object exists.
TEST(HostileNpy, HugeColumnCountIsRefusedBeforeAllocating) {
  TempDir d;
  const auto p = d.write("wide.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 100000000), }",
                                         std::string(864, '\0')));
  const auto start = std::chrono::steady_clock::now();
  const std::string m = error_of(p);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_NE(m.find(p + ": 100000000 columns, more than the 4096 a log may have"), std::string::npos) << m;
  // Within the column limit, the records must still be in the file.
  const auto q = d.write("long.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (100000000, 2), }",
                                         f8({1, 2})));
  EXPECT_NE(error_of(q).find("the header promises 100000000 records of 16 bytes, the file holds 1"), std::string::npos);
}

TEST(HostileNpy, HeaderSizeIsBounded) {
  TempDir d;
  const auto p = d.write("huge_header.npy", npy("{'descr': " + std::string(2'000'000, '(') + "}", "", 2));
  const std::string m = error_of(p);
  EXPECT_NE(m.find(p + ": npy header: "), std::string::npos) << m;
  EXPECT_NE(m.find("more than the 64 KiB allowed"), std::string::npos) << m;
  // A header that claims more bytes than the file has is truncated, not a huge allocation.
  std::string lying = npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", "", 2);
  lying[8] = '\xff';
  lying[9] = '\xff';
  lying[10] = '\x00';
  const auto q = d.write("lying.npy", lying);
  EXPECT_NE(error_of(q).find("truncated header"), std::string::npos);
}

// Nested brackets within the header size limit: refused by depth, not by a stack overflow.
TEST(HostileNpy, NestingDepthIsBounded) {
  TempDir d;
  const auto p = d.write("nested.npy", npy("{'descr': " + std::string(60'000, '(') + "}", "", 2));
  const std::string m = error_of(p);
  EXPECT_NE(m.find(p + ": npy header: nested deeper than 8 levels"), std::string::npos) << m;
  const auto q = d.write("list.npy", npy("{'descr': " + std::string(60'000, '[') + "}", "", 2));
  EXPECT_NE(error_of(q).find("nested deeper than 8 levels"), std::string::npos);
}

TEST(HostileNpy, AGoodFileStillReads) {
  TempDir d;
  const auto p = d.write("ok.npy", npy("{'descr': [('time_s', '<f8'), ('rate_deg_per_h', '<f8')], "
                                       "'fortran_order': False, 'shape': (2,), }",
                                       f8({0.0, 1.5, 0.01, 2.5})));
  auto r = open_log(p, 2);
  r->select({1});
  const auto cols = read_all_columns(*r);
  ASSERT_EQ(cols[0].size(), 2u);
  EXPECT_EQ(cols[0][1], 2.5);
  // One row beyond the limit is refused at open, from the header, before a byte of data is read.
  const std::string m = error_of(p, 1);
  EXPECT_NE(m.find(p + ": more than 1 rows, the limit for a log (--max-rows raises it)"), std::string::npos) << m;
}

TEST(LogLimits, RowLimitIsExactForText) {
  TempDir d;
  std::string text = "time_s,rate_deg_per_h\n";
  for (int i = 0; i < 10; ++i) text += std::to_string(i) + ",1\n";
  const auto p = d.write("ten.csv", text);
  EXPECT_EQ(error_of(p, 10), "");
  const std::string m = error_of(p, 9);
  EXPECT_NE(m.find(p + ": more than 9 rows, the limit for a log (--max-rows raises it)"), std::string::npos) << m;
  const auto j = d.write("ten.jsonl", "{\"a\": 1}\n{\"a\": 2}\n{\"a\": 3}\n");
  EXPECT_NE(error_of(j, 2).find("more than 2 rows"), std::string::npos);
  EXPECT_EQ(error_of(j, std::numeric_limits<std::size_t>::max()), "");
}

TEST(LogLimits, OverlongLineIsRefused) {
  TempDir d;
  const auto p = d.write("long.csv", "rate_deg_per_h\n" + std::string(LineSource::kMaxLineBytes + 10, '1') + "\n");
  const std::string m = error_of(p);
  EXPECT_NE(m.find(p + ":2: line longer than 1 MiB"), std::string::npos) << m;
}

// Wide headers (fuzz findings: a CSV header of 200000 names took over 30 s in a quadratic duplicate check; a JSON
// Lines object of 50000 keys 3.4 s in ordered_json's linear key search): refused at kMaxLogColumns + 1, at a cost
// linear in the header. The check is relative, so that it holds on a slow or loaded machine and under sanitizers:
// 64000 columns against 4100 cost 15.6 times as much if linear, 244 times if quadratic; the bound is 60.
double seconds_to_refuse(const std::string& path) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string m = error_of(path);
    EXPECT_NE(m.find("4096"), std::string::npos) << m;
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

TEST(LogLimits, WideHeadersAreRefusedAtALinearCost) {
  TempDir d;
  auto write = [&](int columns) {
    std::string csv, jsonl = "{";
    for (int i = 0; i < columns; ++i) {
      csv += (i ? ",c" : "c") + std::to_string(i);
      jsonl += (i ? ",\"c" : "\"c") + std::to_string(i) + "\": 1";
    }
    const std::string n = std::to_string(columns);
    return std::pair{d.write("wide" + n + ".csv", csv + "\n"), d.write("wide" + n + ".jsonl", jsonl + "}\n")};
  };
  const auto [csv_small, jsonl_small] = write(4100);
  const auto [csv_large, jsonl_large] = write(64000);
  EXPECT_LT(seconds_to_refuse(csv_large), 60.0 * seconds_to_refuse(csv_small) + 0.05);
  EXPECT_LT(seconds_to_refuse(jsonl_large), 60.0 * seconds_to_refuse(jsonl_small) + 0.05);
}

TEST(LogLimits, ValueBoundsNameFileLineAndColumn) {
  TempDir d;
  const auto p = d.write("big.csv", "time_s,rate_deg_per_h\n0,1\n0.01,1e308\n");
  auto r = open_log(p);
  r->select({1, 0});
  r->bound_values({ValueBound{1e9, "|rate| must not exceed 1e9 deg/h"}, std::nullopt});
  try {
    read_all_columns(*r);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              p + ":3: rate_deg_per_h: 1e+308 is out of range: |rate| must not exceed 1e9 deg/h");
  }
}

TEST(HostileText, SpecialFilesAreRefused) {
  TempDir d;
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: is a character device, not a log"), std::string::npos);
  const std::string fifo = d.fifo("pipe.csv");
  EXPECT_NE(error_of(fifo).find("is a FIFO, not a log"), std::string::npos);
  const std::string a = d.symlink_loop("a.csv");
  EXPECT_NE(error_of(a).find("too many levels of symbolic links"), std::string::npos);
  EXPECT_NE(error_of(d.path("")).find("is a folder"), std::string::npos);
}

// A bad field with terminal escapes, or megabytes long, is quoted escaped and cut.
TEST(HostileText, QuotedFieldsAreEscapedAndCut) {
  TempDir d;
  const auto p = d.write("esc.csv", "rate_deg_per_h\n1\n\x1b]0;pwned\x07\r\n");
  const std::string m = error_of(p);
  EXPECT_NE(m.find(p + ":3: rate_deg_per_h: '\\x1b]0;pwned\\x07' is not a number"), std::string::npos) << m;
  const auto q = d.write("long.csv", "rate_deg_per_h\n1\n" + std::string(900'000, 'x') + "\n");
  const std::string n = error_of(q);
  EXPECT_LT(n.size(), q.size() + 200);
  const std::string cut = std::string(1, '\'') + std::string(kQuotedFieldBytes - 3, 'x') + "...' is not a number";
  EXPECT_NE(n.find(cut), std::string::npos);
  const auto j = d.write("esc.jsonl", "{\"a\": 1}\n{\"a\": \"\\u001b[2J" + std::string(1000, 'y') + "\"}\n");
  const std::string k = error_of(j);
  EXPECT_NE(k.find(":2: a: not a number: '\"\\u001b[2J"), std::string::npos) << k;  // JSON's own escape
  EXPECT_LT(k.size(), j.size() + 200);
}

// A deeply nested value where a number belongs: named by its type, not dumped (recursively) into the message.
TEST(HostileText, DeeplyNestedJsonValueIsNamedNotDumped) {
  TempDir d;
  const auto j = d.write("deep.jsonl", "{\"a\": 1}\n{\"a\": " + std::string(400'000, '[') + std::string(400'000, ']') +
                                           "}\n");
  const std::string m = error_of(j);
  EXPECT_NE(m.find(j + ":2: a: not a number: an array"), std::string::npos) << m.substr(0, 200);
}

}  // namespace
}  // namespace foglab
