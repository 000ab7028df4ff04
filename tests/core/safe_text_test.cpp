// printable() / quote_input() (core/safe_text.hpp) and the InputError messages made with them: control bytes and
// malformed UTF-8 shown as \xHH, well-formed UTF-8 kept, long text cut at a character boundary with "...".
#include "foglab/core/safe_text.hpp"

#include <string>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"

namespace foglab {
namespace {

bool has_control_byte(const std::string& s) {
  for (const char c : s) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7F) return true;
  }
  return false;
}

TEST(SafeText, ControlBytesAreEscaped) {
  EXPECT_EQ(printable("a\x1b[2Jb\a\r\n\t\x7f", 100), "a\\x1b[2Jb\\x07\\x0d\\x0a\\x09\\x7f");
  EXPECT_EQ(printable(std::string("nul\0x", 5), 100), "nul\\x00x");
}

TEST(SafeText, WellFormedUtf8IsKeptMalformedEscaped) {
  EXPECT_EQ(printable("1.5 \xc2\xb0/h \xc2\xb5rad \xe2\x82\xac \xf0\x9f\x98\x80", 100),
            "1.5 \xc2\xb0/h \xc2\xb5rad \xe2\x82\xac \xf0\x9f\x98\x80");
  EXPECT_EQ(printable("\xff\xfe", 100), "\\xff\\xfe");
  EXPECT_EQ(printable("\xc0\x80", 100), "\\xc0\\x80");          // overlong NUL
  EXPECT_EQ(printable("\xed\xa0\x80", 100), "\\xed\\xa0\\x80");  // a UTF-16 surrogate
  EXPECT_EQ(printable("\xc2\x9b", 100), "\\xc2\\x9b");          // U+009B, the C1 CSI
  EXPECT_EQ(printable("\xe2\x82", 100), "\\xe2\\x82");          // cut sequence
}

TEST(SafeText, LongTextIsCutWithinTheLimit) {
  const std::string cut = printable(std::string(5'000'000, '7'), 80);
  EXPECT_EQ(cut.size(), 80u);
  EXPECT_EQ(cut.substr(77), "...");
  // Never inside an escape or a UTF-8 sequence.
  const std::string esc = printable(std::string(100, '\x1b'), 10);
  EXPECT_EQ(esc, "\\x1b...");
  const std::string utf = printable(std::string(30, 'a') + "\xe2\x82\xac\xe2\x82\xac", 34);
  EXPECT_EQ(utf, std::string(30, 'a') + "...");
}

TEST(SafeText, IsIdempotent) {
  const std::string once = printable("x\x1b\\x1b" + std::string(300, 'y') + "\xff", 120);
  EXPECT_EQ(printable(once, 120), once);
}

TEST(SafeText, QuotedCutsToTheFieldLimit) {
  const std::string q = quote_input(std::string(1000, 'z'));
  EXPECT_EQ(q.size(), kQuotedFieldBytes + 2);
  EXPECT_EQ(q.front(), '\'');
  EXPECT_EQ(q.substr(q.size() - 4), "...'");
}

// The central enforcement: whatever text an InputError is built from, its message is one printable, bounded line.
TEST(SafeText, InputErrorMessagesAreOnePrintableBoundedLine) {
  const InputError e("f.csv:3: rate: '" + std::string(5'000'000, '\x07') + "\r\n\x1b]0;owned\x07' is not a number");
  const std::string m = e.what();
  EXPECT_FALSE(has_control_byte(m));
  EXPECT_LE(m.size(), kMessageBytes);
  EXPECT_EQ(m.rfind("f.csv:3: rate: '\\x07", 0), 0u);
  // Wrapping a message in another (load_config wraps a table's error) changes nothing already made safe.
  const InputError inner("t.csv:2: error_rad: 'x\x1b' is not a finite number");
  const InputError outer(located_message("g.toml", 7, "crosstalk.table", inner.what()));
  EXPECT_EQ(std::string(outer.what()),
            "g.toml:7: crosstalk.table: t.csv:2: error_rad: 'x\\x1b' is not a finite number");
}

}  // namespace
}  // namespace foglab
