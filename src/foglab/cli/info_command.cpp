// `foglab info GYRO.toml`: the derived quantities of PHYSICS.md section 2, the dead band the closed forms predict,
// and every parameter of the configuration.
#include <iostream>
#include <memory>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/gyro_info.hpp"
#include "foglab/report/result_tables.hpp"

namespace foglab::cli {

Command register_info(CLI::App& root) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* app = root.add_subcommand("info", "derived quantities of a gyro configuration");
  add_gyro_options(*app, *options);
  return {app, [options] {
            const GyroConfig config = load_gyro(*options);
            if (options->json) print_json(to_json(gyro_info(config)));
            else std::cout << gyro_info_text(config);
            return 0;
          }};
}

}  // namespace foglab::cli
