// The layer order of src/foglab (README "Architecture", docs/architecture.md), enforced on the include graph:
//   core < config < plant < stimulus < loop < procedures < report < cli,
// with analysis and io beside config on core alone (generic numerics and files that know no gyro), used from
// procedures up. A file of layer L may include a header of layer M only if M is L itself or one that L builds on
// (kAllowed); every `#include "foglab/<layer>/..."` of every file under src/foglab is checked.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

// What each layer builds on (besides itself).
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {}},
    {"config", {"core"}},
    {"plant", {"core", "config"}},
    {"stimulus", {"core"}},
    {"loop", {"core", "config", "plant", "stimulus"}},
    {"analysis", {"core"}},
    {"io", {"core"}},
    {"procedures", {"core", "config", "plant", "stimulus", "loop", "analysis", "io"}},
    {"report", {"core", "config", "plant", "stimulus", "loop", "analysis", "io", "procedures"}},
    {"cli", {"core", "config", "plant", "stimulus", "loop", "analysis", "io", "procedures", "report"}},
};

struct Violation {
  std::string file;
  int line;
  std::string text;
};

// The layer L of a line `#include "foglab/L/..."` (or <...>, blanks allowed around '#'), "" for any other line.
// Read by hand, not with std::regex: gcc 12 at -O1 with the sanitizers (make sanitize) reports a false
// -Wmaybe-uninitialized inside <regex>.
std::string included_layer(std::string_view line) {
  const auto skip_blanks = [&line] {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
  };
  const auto take = [&line](std::string_view word) {
    if (!line.starts_with(word)) return false;
    line.remove_prefix(word.size());
    return true;
  };
  skip_blanks();
  if (!take("#")) return {};
  skip_blanks();
  if (!take("include")) return {};
  skip_blanks();
  if (!take("\"foglab/") && !take("<foglab/")) return {};
  const std::size_t end = line.find_first_not_of("abcdefghijklmnopqrstuvwxyz_");
  if (end == 0 || end == std::string_view::npos || line[end] != '/') return {};
  return std::string(line.substr(0, end));
}

// The includes of `text` (a file of `layer`) that run up or across the order, with their line numbers.
std::vector<Violation> violations_in(const std::string& layer, const std::string& file, std::istream& text) {
  std::vector<Violation> out;
  std::string line;
  int number = 0;
  while (std::getline(text, line)) {
    ++number;
    const std::string target = included_layer(line);
    if (target.empty()) continue;
    const auto it = kAllowed.find(layer);
    const bool ok = target == layer || (it != kAllowed.end() && it->second.count(target) > 0);
    if (!ok) out.push_back({file, number, line});
  }
  return out;
}

TEST(Layering, TheCheckFindsAnIncludeThatRunsUp) {
  std::istringstream up("#include <cmath>\n#include \"foglab/core/error.hpp\"\n  #include \"foglab/loop/ramp.hpp\"\n");
  const auto v = violations_in("plant", "x.cpp", up);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].line, 3);
  std::istringstream across("#include \"foglab/io/log_reader.hpp\"\n");
  EXPECT_EQ(violations_in("analysis", "y.cpp", across).size(), 1u);
  std::istringstream down("#include \"foglab/analysis/allan_deviation.hpp\"\n#include \"foglab/loop/ramp.hpp\"\n");
  EXPECT_TRUE(violations_in("procedures", "z.cpp", down).empty());
}

TEST(Layering, TheIncludeReaderTakesTheLayerOfAFoglabIncludeOnly) {
  EXPECT_EQ(included_layer("#include \"foglab/loop/ramp.hpp\""), "loop");
  EXPECT_EQ(included_layer("\t# include <foglab/core/error.hpp>"), "core");
  EXPECT_EQ(included_layer("#include \"foglab/cli_lib/x.hpp\""), "cli_lib");
  EXPECT_EQ(included_layer("#include \"foglab/version.hpp\""), "");
  EXPECT_EQ(included_layer("#include \"foglab//x.hpp\""), "");
  EXPECT_EQ(included_layer("// #include \"foglab/loop/ramp.hpp\""), "");
  EXPECT_EQ(included_layer("#include \"other/loop/ramp.hpp\""), "");
  EXPECT_EQ(included_layer("#include <cmath>"), "");
}

TEST(Layering, NoIncludeInSrcRunsUpTheLayerOrder) {
  const fs::path root = fs::path(FOGLAB_SOURCE_DIR) / "src" / "foglab";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int files = 0;
  std::vector<Violation> all;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext != ".hpp" && ext != ".cpp") continue;
    const std::string layer = fs::relative(entry.path(), root).begin()->string();
    ASSERT_TRUE(kAllowed.count(layer)) << "a folder of src/foglab with no place in the layer order: " << layer;
    std::ifstream in(entry.path());
    for (auto& v : violations_in(layer, fs::relative(entry.path(), root).string(), in)) all.push_back(v);
    ++files;
  }
  EXPECT_GT(files, 100);
  for (const auto& v : all) ADD_FAILURE() << v.file << ":" << v.line << ": runs up the layers: " << v.text;
}

}  // namespace
