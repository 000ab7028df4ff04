// `foglab init [--preset chen2020|minimal] FILE.toml [--force]`: writes a commented gyro configuration with every
// key, its unit, default, range and meaning (config/config_template.hpp, from the section visitors). An existing
// FILE is kept unless --force; the file is written atomically.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/config_template.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/atomic_file.hpp"

namespace foglab::cli {
namespace {

struct InitCliOptions {
  CommonOptions common;
  std::string path;
  std::string preset = "chen2020";
  bool force = false;
};

int run_init_cli(const InitCliOptions& o) {
  const ConfigPreset preset = parse_enum<ConfigPreset>(o.preset, "--preset");
  std::error_code ec;
  if (std::filesystem::exists(o.path, ec) && !o.force) {
    throw InputError(fmt::format("{}: exists; --force replaces it", quote_input(o.path)));
  }
  AtomicFile file(o.path);
  file.write(config_template(preset));
  file.commit();
  if (o.common.json) {
    print_json({{"path", o.path}, {"preset", o.preset}});
  } else {
    std::cout << fmt::format(
        "foglab init: wrote {} (preset {}): every key with its unit, default and meaning.\n"
        "  next: edit it, then foglab info {} (marks the defaults), foglab plan {}\n",
        printable(o.path, kMessageBytes), o.preset, printable(o.path, kMessageBytes), printable(o.path, kMessageBytes));
  }
  return 0;
}

}  // namespace

Command register_init(CLI::App& root) {
  auto o = std::make_shared<InitCliOptions>();
  CLI::App* app = root.add_subcommand("init", "write a commented gyro configuration to start from");
  app->add_option("file", o->path, "the configuration to write")
      ->required()
      ->type_name("FILE.toml")
      ->check(non_empty_file_name());
  app->add_option("--preset", o->preset,
                  "chen2020: the paper's gyro, every key set | minimal: the required keys, the rest commented out")
      ->check(CLI::IsMember({"chen2020", "minimal"}));
  app->add_flag("--force", o->force, "replace FILE if it exists");
  add_output_options(*app, o->common);
  return {app, [o] { return run_init_cli(*o); }};
}

}  // namespace foglab::cli
