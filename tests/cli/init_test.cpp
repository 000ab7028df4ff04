// `foglab init`: the file it writes holds every key of every section (from the visitors), reads back to its preset
// (chen2020: exactly examples/chen2020.toml's gyro), is refused over an existing file without --force; `info` marks
// the values a file leaves at their defaults.
#include <algorithm>
#include <fstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "cli_fixture.hpp"
#include "foglab/config/config_template.hpp"
#include "foglab/config/config_toml.hpp"
#include "foglab/config/load_config.hpp"

namespace {

using foglab::test::run_cli;

class Init : public foglab::test::CliFixture {
 protected:
  Init() : CliFixture("init") {}
};

TEST_F(Init, Chen2020ReadsBackToThePapersGyro) {
  const std::string path = (dir_ / "paper.toml").string();
  const foglab::test::CliRun r = run_cli("init --preset chen2020 " + path, dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  foglab::GyroConfig written = foglab::load_gyro_config(path);
  foglab::GyroConfig example = foglab::load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
  EXPECT_EQ(foglab::config_to_toml(written), foglab::config_to_toml(example));
  EXPECT_EQ(run_cli("info " + path + " --json", dir_).out,
            run_cli("info " + std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml --json", dir_).out);
}

TEST_F(Init, EveryKeyIsWrittenWithItsMeaning) {
  for (const foglab::ConfigPreset preset : {foglab::ConfigPreset::kChen2020, foglab::ConfigPreset::kMinimal}) {
    const std::string text = foglab::config_template(preset);
    foglab::GyroConfig c;
    c.for_each_section([&](auto& section) {
      auto check = [&](std::string_view key, auto&, const foglab::FieldInfo& info) {
        // "key = value   # unit; doc; ...": as a line or a commented-out line, the doc after the value's '#'.
        // (Plain string search: std::regex trips GCC 12's -Wmaybe-uninitialized at -O1, in the sanitizer build.)
        bool found = false;
        std::size_t start = 0;
        while (!found && start < text.size()) {
          const std::size_t end = std::min(text.find('\n', start), text.size());
          std::string_view l(text.data() + start, end - start);
          if (l.rfind("# ", 0) == 0) l.remove_prefix(2);
          const std::string head = std::string(key) + " = ";
          const std::size_t hash = l.find("# ");
          found = l.rfind(head, 0) == 0 && hash != std::string_view::npos &&
                  l.find(info.doc, hash) != std::string_view::npos;
          start = end + 1;
        }
        EXPECT_TRUE(found) << key;
      };
      section.visit(check);
    });
    EXPECT_EQ(foglab::config_to_toml(foglab::parse_gyro_config(text, "init.toml")),
              foglab::config_to_toml(foglab::preset_config(preset)));
  }
}

TEST_F(Init, AnExistingFileIsKeptWithoutForce) {
  const std::string path = (dir_ / "mine.toml").string();
  std::ofstream(path) << "# mine\n";
  foglab::test::expect_one_line_error("init " + path, dir_, {"exists; --force replaces it"});
  EXPECT_EQ(foglab::test::slurp(path), "# mine\n");
  EXPECT_EQ(run_cli("init --preset minimal --force " + path, dir_).status, 0);
  EXPECT_NE(foglab::test::slurp(path).find("# latitude_deg = 39.98"), std::string::npos);
  foglab::test::expect_one_line_error("init --preset fancy " + path, dir_, {"--preset"});
}

TEST_F(Init, InfoMarksTheValuesLeftAtTheirDefaults) {
  const std::string path = (dir_ / "g.toml").string();
  std::ofstream(path) << "[optics]\ncoil_length_m = 1000\ncoil_diameter_m = 0.1\nwavelength_nm = 1310\n"
                         "[site]\nlatitude_deg = 45.0\n";
  const foglab::test::CliRun r = run_cli("info " + path, dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  auto line_of = [&](const std::string& key) {
    const std::size_t at = r.out.find("\n  " + key + " ");
    return at == std::string::npos ? std::string() : r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
  };
  EXPECT_EQ(line_of("coil_length_m").find(" default "), std::string::npos) << line_of("coil_length_m");
  EXPECT_EQ(line_of("latitude_deg").find(" default "), std::string::npos) << line_of("latitude_deg");
  EXPECT_NE(line_of("axis_azimuth_deg").find(" default "), std::string::npos) << line_of("axis_azimuth_deg");
  EXPECT_NE(line_of("ramp_bits").find(" default "), std::string::npos) << line_of("ramp_bits");
}

}  // namespace
