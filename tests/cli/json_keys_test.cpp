// Every command's --json keys against the checked-in lists of tests/cli/json_keys/ (SPEC.md's fields are a contract
// with users' scripts): the key paths of each case of cases.txt, object keys joined by '.', an array's objects under
// '[]' (the union of their keys), must be exactly the list's. list_keys.py (re)writes the lists from a binary, only
// when a key is added or removed on purpose.
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

void key_paths(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      const std::string p = prefix.empty() ? k : prefix + "." + k;
      out.insert(p);
      key_paths(v, p, out);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) {
      if (e.is_object() || e.is_array()) key_paths(e, prefix + "[]", out);
    }
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size())) s.replace(i, from.size(), to);
  return s;
}

class JsonKeys : public foglab::test::CliFixture {
 protected:
  JsonKeys() : CliFixture("json_keys") {}
  // The paper's gyro with another k (and output rate or ramp width), as list_keys.py writes it.
  void write_gyro(const std::string& name, const std::string& k, const std::string& rate, const std::string& bits) {
    std::string text = foglab::test::slurp(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
    text = replaced(text, "\nk = 1.6e-7", "\nk = " + k);
    if (!rate.empty()) text = replaced(text, "output_rate_hz = 100.0", "output_rate_hz = " + rate);
    if (!bits.empty()) text = replaced(text, "ramp_bits = 15", "ramp_bits = " + bits);
    std::ofstream(dir_ / name) << text;
  }
};

TEST_F(JsonKeys, EveryCommandWritesTheKeysOfItsCheckedInList) {
  write_gyro("fast.toml", "1e-4", "4000.0", "");
  write_gyro("fast5.toml", "1e-5", "1000.0", "");
  write_gyro("supp.toml", "1e-3", "", "18");
  const fs::path lists = fs::path(FOGLAB_SOURCE_DIR) / "tests" / "cli" / "json_keys";
  std::ifstream cases(lists / "cases.txt");
  ASSERT_TRUE(cases) << lists;
  std::string line;
  int checked = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::string name = line.substr(0, line.find(' '));
    const std::string args =
        replaced(replaced(line.substr(line.find(' ') + 1), "{src}", FOGLAB_SOURCE_DIR), "{dir}", dir_.string());
    std::string out;
    ASSERT_EQ(run(args, &out), 0) << name << ": " << args;
    std::set<std::string> got;
    key_paths(nlohmann::json::parse(out), "", got);
    std::set<std::string> want;
    std::ifstream list(lists / (name + ".txt"));
    ASSERT_TRUE(list) << name;
    for (std::string key; std::getline(list, key);) {
      if (!key.empty()) want.insert(key);
    }
    for (const auto& k : want) EXPECT_TRUE(got.count(k)) << name << ": key " << k << " is missing";
    for (const auto& k : got) EXPECT_TRUE(want.count(k)) << name << ": key " << k << " is not in " << name << ".txt";
    ++checked;
  }
  EXPECT_EQ(checked, 17);
}

}  // namespace
