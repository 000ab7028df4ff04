// `foglab plan GYRO.toml [--precision 2%]`: before any run, what each dead-band method needs on this gyro, from the
// closed forms (procedures/deadband_plan.hpp): tau/k, the lag per unit sweep rate, and for the injected sweep, the
// adaptive search and the turntable the recommended sweep and table rates and the gyro time for the precision.
#include <iostream>
#include <memory>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/deadband_plan.hpp"
#include "foglab/report/result_tables.hpp"

namespace foglab::cli {

Command register_plan(CLI::App& root) {
  auto common = std::make_shared<CommonOptions>();
  auto precision = std::make_shared<std::string>("2%");
  CLI::App* app = root.add_subcommand("plan", "what each dead-band method needs on this gyro, before it runs");
  add_gyro_options(*app, *common);
  app->add_option("--precision", *precision, "of the half width: 2% or 0.02")->type_name("P");
  return {app, [common, precision] {
            const GyroConfig config = load_gyro(*common);
            const DeadbandPlan plan = plan_deadband(config, parse_precision(*precision));
            if (common->json) print_json(to_json(plan));
            else std::cout << plan_text(plan);
            return 0;
          }};
}

}  // namespace foglab::cli
