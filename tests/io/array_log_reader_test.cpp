// ArrayLogReader: columns in memory read as a log file is, strides, the row limit, bounds and the messages.
#include "foglab/io/array_log_reader.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"

namespace foglab {
namespace {

TEST(ArrayLogReader, ReadsTheSelectedColumnsRowByRowWithStrides) {
  const std::vector<double> rows{1, 10, 2, 20, 3, 30};  // two interleaved columns
  const std::vector<double> t{0.0, 0.1, 0.2};
  ArrayLogReader r("<array>", {{"a", rows.data(), 3, 2}, {"b", rows.data() + 1, 3, 2}, {"time_s", t.data(), 3, 1}});
  EXPECT_EQ(r.columns(), (std::vector<std::string>{"a", "b", "time_s"}));
  EXPECT_EQ(r.rows_hint(), 3u);
  r.select({2, 1});
  std::vector<double> out(4);  // two rows per read
  ASSERT_EQ(r.read(out), 2u);
  EXPECT_EQ(out, (std::vector<double>{0.0, 10, 0.1, 20}));
  EXPECT_EQ(r.line_of(1), 2);
  ASSERT_EQ(r.read(out), 1u);
  EXPECT_EQ(out[0], 0.2);
  EXPECT_EQ(out[1], 30);
  EXPECT_EQ(r.line_of(0), 3);
  EXPECT_EQ(r.read(out), 0u);
}

TEST(ArrayLogReader, RefusesNonFiniteValuesBoundsAndTooManyRows) {
  const std::vector<double> v{1.0, std::numeric_limits<double>::quiet_NaN(), 3.0};
  ArrayLogReader r("<array>", {{"x", v.data(), 3, 1}});
  r.select({0});
  std::vector<double> out(8);
  try {
    r.read(out);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "<array>:2: x: not a finite number");
  }
  const std::vector<double> w{1.0, 5.0};
  ArrayLogReader b("<array>", {{"x", w.data(), 2, 1}});
  b.select({0});
  b.bound_values({ValueBound{2.0, "|x| <= 2"}});
  EXPECT_THROW(b.read(out), InputError);
  ArrayLogReader m("<array>", {{"x", w.data(), 2, 1}});
  EXPECT_THROW(m.limit_rows(1), InputError);
}

TEST(ArrayLogReader, RefusesColumnsOfDifferentLengthsOrNames) {
  const std::vector<double> v{1.0, 2.0};
  EXPECT_THROW(ArrayLogReader("<array>", {}), InputError);
  EXPECT_THROW(ArrayLogReader("<array>", {{"x", v.data(), 2, 1}, {"y", v.data(), 1, 1}}), InputError);
  EXPECT_THROW(ArrayLogReader("<array>", {{"x", v.data(), 2, 1}, {"x", v.data(), 2, 1}}), InputError);
}

}  // namespace
}  // namespace foglab
