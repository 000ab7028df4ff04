// foglab._foglab: the library's typed calls for Python (docs/studies.md, README "Python"). Every function converts
// its keyword arguments into the front-end structs the CLI fills from its options (procedures/command_options.hpp:
// the same defaults, checks and one-line messages), releases the GIL, calls the library and returns the typed
// result (results.hpp). Input errors raise foglab.InputError (a ValueError) with the CLI's message, broken
// invariants foglab.InternalError. Docstrings carry the CLI's own --help of the command.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "foglab/cli/command.hpp"
#include "foglab/config/board_config.hpp"
#include "foglab/config/config_toml.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/io/array_log_reader.hpp"
#include "foglab/procedures/allan_log.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/procedures/deadband_arguments.hpp"
#include "foglab/procedures/rate_log.hpp"
#include "foglab/procedures/run_time_estimate.hpp"
#include "foglab/report/command_reports.hpp"
#include "foglab/report/report_page.hpp"
#include "results.hpp"

namespace foglab::python {
namespace {

struct Gyro {
  GyroConfig config;
};

struct Board {
  BoardConfig config;
  std::string path;
};

// A rate or duration argument as the CLI's text: a str as given (units allowed), a number as Python's repr of the
// float (the shortest text that parses back to the same double), so "0.2" and 0.2 give the same bits.
std::string quantity_text(const py::handle& v, const std::string& option) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  // An int as the CLI's text ("-1", not "-1.0"), so that messages quote what was given.
  if (py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__float__")) {
    throw py::type_error(option + ": expected a number or a string with a unit, got " +
                         py::repr(v).cast<std::string>());
  }
  return py::repr(py::reinterpret_borrow<py::object>(v).attr("__float__")()).cast<std::string>();
}
std::string optional_text(const py::object& v, const std::string& option) {
  return v.is_none() ? std::string() : quantity_text(v, option);
}
std::string path_text(const py::object& v) {
  if (v.is_none()) return "";
  return py::str(py::module_::import("os").attr("fspath")(v)).cast<std::string>();
}

// --seed N: a whole number in [0, max], as the CLI's option check words it.
void apply_seed(GyroConfig& config, const std::optional<std::int64_t>& seed) {
  if (!seed) return;
  if (*seed < 0) {
    throw InputError(fmt::format("--seed: must be a whole number in [0, {}] (got '{}')",
                                 std::numeric_limits<std::int64_t>::max(), *seed));
  }
  config.noise.seed = *seed;
}

// A gyro argument: a Gyro, or a path to its TOML file.
GyroConfig gyro_of(const py::object& g) {
  if (py::isinstance<Gyro>(g)) return g.cast<const Gyro&>().config;
  return load_gyro_config(path_text(g));
}

void check_out(const std::string& out) {
  if (out.empty()) return;
  if (const std::string problem = trace_extension_problem(out); !problem.empty()) throw InputError("--out: " + problem);
}

// The CLI's --help of one command: the docstring's second half.
std::string cli_help(cli::Command (*reg)(CLI::App&)) {
  CLI::App root("foglab");
  const cli::Command c = reg(root);
  return c.app->help("", CLI::AppFormatMode::Sub);
}

std::string doc(const std::string& intro, cli::Command (*reg)(CLI::App&), const std::string& command) {
  return intro + "\n\nThe options are the command line's (keyword = option without '--', '-' as '_'; from_ for "
                 "--from); rates are numbers in deg/h or strings with a unit, durations numbers in s or strings "
                 "with a unit. `foglab " +
         command + " --help`:\n\n" + cli_help(reg);
}

bool is_log_file(const py::object& log) {
  return py::isinstance<py::str>(log) || py::isinstance(log, py::module_::import("os").attr("PathLike"));
}

std::string columns_text(const py::object& c) {
  if (c.is_none()) return "";
  if (py::isinstance<py::str>(c) || py::isinstance<py::int_>(c)) return py::str(c).cast<std::string>();
  std::string s;
  for (const auto& x : c) s += (s.empty() ? "" : ",") + py::str(x).cast<std::string>();
  return s;
}

// The columns of an array argument: a 1-D array (column "0"), a 2-D array (columns "0", "1", ...: a .npy's
// layout), or a mapping of names to 1-D arrays. The arrays (as float64; a copy only when the caller's is of another
// dtype) are kept in `keep` while the reader points into them.
std::vector<ArrayColumn> columns_of(const py::object& data, std::vector<py::array_t<double>>& keep) {
  auto as_array = [&](const py::handle& a) -> const py::array_t<double>& {
    keep.push_back(py::array_t<double, py::array::forcecast>::ensure(a));
    if (!keep.back()) throw py::type_error("expected an array of numbers, got " + py::repr(a).cast<std::string>());
    return keep.back();
  };
  std::vector<ArrayColumn> cols;
  const auto stride = [](const py::array& a, int axis) { return static_cast<std::size_t>(a.strides(axis)) / sizeof(double); };
  if (py::hasattr(data, "keys")) {
    for (const auto& item : py::dict(data)) {
      const std::string name = py::str(item.first).cast<std::string>();
      const auto& a = as_array(item.second);
      if (a.ndim() != 1) throw InputError("<array>: column '" + name + "': expected a 1-D array");
      cols.push_back({name, a.data(), static_cast<std::size_t>(a.shape(0)), stride(a, 0)});
    }
    return cols;
  }
  const auto& a = as_array(data);
  if (a.ndim() == 1) return {{"0", a.data(), static_cast<std::size_t>(a.shape(0)), stride(a, 0)}};
  if (a.ndim() != 2) throw InputError("<array>: expected a 1-D or 2-D array, or a dict of columns");
  for (py::ssize_t c = 0; c < a.shape(1); ++c) {
    cols.push_back({std::to_string(c), a.data() + c * static_cast<py::ssize_t>(stride(a, 1)),
                    static_cast<std::size_t>(a.shape(0)), stride(a, 0)});
  }
  return cols;
}

// The CLI's log options from the keywords; arrays are read through an ArrayLogReader named "<array>".
LogOptions log_options(const py::object& log, const py::object& rate_col, const py::object& time_col,
                       const py::object& applied_col, const std::string& units, std::optional<double> rate_hz,
                       const py::object& gyro, std::optional<std::size_t> max_rows,
                       std::vector<py::array_t<double>>& keep) {
  LogOptions o;
  o.rate_col = columns_text(rate_col);
  o.time_col = columns_text(time_col);
  o.applied_col = columns_text(applied_col);
  o.units = units;
  o.units_given = units != LogOptions{}.units;  // the keyword's default leaves the column names' units
  if (!gyro.is_none()) {
    o.gyro = py::isinstance<Gyro>(gyro) ? gyro.cast<const Gyro&>().config.source_file : path_text(gyro);
    if (o.gyro.empty()) throw InputError("--gyro: a Gyro built from text has no file; give its path");
  }
  if (rate_hz) {
    check_number_in(*rate_hz, "--rate-hz", kLogRateHzRange);
    o.rate_hz = *rate_hz;
  }
  if (max_rows) o.max_rows = *max_rows;
  if (is_log_file(log)) {
    o.path = path_text(log);
    return o;
  }
  o.path = "<array>";
  o.open = [cols = columns_of(log, keep)] { return std::make_unique<ArrayLogReader>("<array>", cols); };
  return o;
}

// The long-run policy's announcement, on stderr as the CLI prints it.
void announce(const char* command, const std::optional<std::string>& said) {
  if (said) py::print(std::string("foglab ") + command + ": " + *said, py::arg("file") = py::module_::import("sys").attr("stderr"));
}

std::string taus_text(const py::object& taus) {
  if (py::isinstance<py::str>(taus)) return taus.cast<std::string>();
  std::string s;
  for (const auto& t : taus) s += (s.empty() ? "" : ",") + quantity_text(t, "--taus");
  return s;
}

}  // namespace

}  // namespace foglab::python

PYBIND11_MODULE(_foglab, m) {
  using namespace foglab;
  using namespace foglab::python;
  m.doc() = "foglab's library calls (the CLI's commands) for Python; import foglab rather than this module.";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<InternalError> internal_error(m, "InternalError", PyExc_RuntimeError);
  input_error.doc() = "Bad input (a config, an option, a log): the CLI's one-line message, its exit status 2.";
  internal_error.doc() = "A broken invariant inside foglab (the CLI's exit status 1): a bug to report.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(input_error.ptr(), printable(e.what(), kMessageBytes).c_str());
    } catch (const InternalError& e) {
      PyErr_SetString(internal_error.ptr(), e.what());
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      PyErr_SetString(internal_error.ptr(), e.what());
    }
  });

  bind_results(m);
  m.attr("__version__") = foglab_version();

  py::class_<Gyro>(m, "Gyro",
                   "A gyro configuration (SPEC.md's TOML): Gyro.load(path), Gyro.from_dict(d), g.with_(**changes), "
                   "g.to_toml(), g.to_dict(), g.info().")
      .def_static("load", [](const py::object& path) { return Gyro{load_gyro_config(path_text(path))}; },
                  py::arg("path"), "Loads GYRO.toml; InputError naming the file, line and key of a bad value.")
      .def_static("from_toml",
                  [](const std::string& text, const std::string& source, const std::string& base_dir) {
                    return Gyro{parse_gyro_config(text, source, base_dir)};
                  },
                  py::arg("text"), py::arg("source") = "<toml>", py::arg("base_dir") = ".",
                  "Parses TOML text; `source` stands for the file name in messages, paths resolve against base_dir.")
      .def("to_toml", [](const Gyro& g) { return config_to_toml(g.config); },
           "The configuration as TOML text that Gyro.from_toml reads back to the same values.")
      .def("to_dict", [](const Gyro& g) { return json_to_py(report_config_json(g.config)); },
           "The configuration as a dict: name, then one dict per section, enums by name (foglab info --json's "
           "\"config\").")
      .def("info", [](const Gyro& g) { return std::make_shared<InfoOutcome>(InfoOutcome{gyro_info(g.config)}); },
           "Derived quantities and the closed-form dead band: foglab info --json.")
      .def_property_readonly("name", [](const Gyro& g) { return g.config.name; })
      .def_property_readonly("source_file", [](const Gyro& g) { return g.config.source_file; },
                             "The TOML file it came from ('' for one built from text).")
      .def("__repr__", [](const Gyro& g) {
        return "foglab.Gyro(" + g.config.name + (g.config.source_file.empty() ? "" : ", " + g.config.source_file) + ")";
      })
      .def(py::pickle([](const Gyro& g) { return py::make_tuple(config_to_toml(g.config), g.config.source_file); },
                      [](const py::tuple& t) {
                        Gyro g{parse_gyro_config(t[0].cast<std::string>(), t[1].cast<std::string>())};
                        g.config.source_file = t[1].cast<std::string>();
                        return g;
                      }));

  // The TOML literal of a value of a config dict (from_dict): the same writers as config_to_toml.
  m.def("_toml_value", [](const py::handle& v) -> std::string {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
    if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
      const double x = v.cast<double>();
      if (std::isnan(x)) return "nan";
      if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
      return toml_float(x);
    }
    if (py::isinstance<py::str>(v)) return toml_quoted(v.cast<std::string>());
    throw py::type_error("a config value must be a bool, a number or a string, got " + py::repr(v).cast<std::string>());
  });

  m.def(
      "simulate",
      [](const py::object& gyro, const py::object& rate, const py::object& duration, const std::string& engine,
         const py::object& out, std::optional<std::int64_t> seed, bool trace, bool allow_long) {
        auto o = std::make_shared<SimulateOutcome>();
        o->config = gyro_of(gyro);
        apply_seed(o->config, seed);
        SimulateArguments t;
        t.rate = quantity_text(rate, "--rate");
        t.duration = quantity_text(duration, "--duration");
        t.engine = engine;
        t.out = path_text(out);
        check_out(t.out);
        SimulateOptions opt = simulate_options_from(t, o->config);
        announce("simulate", check_run_time_consent("--duration", static_cast<double>(simulate_steps(o->config, opt)),
                                                    opt.engine, o->config, allow_long));
        {
          py::gil_scoped_release release;
          if (trace) {
            o->trace.emplace();
            o->trace->reserve(static_cast<std::size_t>(simulate_steps(o->config, opt) / derive(o->config).steps_per_output + 1));
            opt.on_output = [t = &*o->trace](const OutputSample& s) { t->add(s); };
          }
          o->result = run_simulate(o->config, opt);
        }
        return o;
      },
      py::arg("gyro"), py::arg("rate") = SimulateArguments{}.rate,
      py::arg("duration") = SimulateArguments{}.duration, py::arg("engine") = SimulateArguments{}.engine,
      py::arg("out") = py::none(), py::arg("seed") = py::none(), py::arg("trace") = true,
      py::arg("allow_long") = false,
      doc("A constant-rate closed-loop run; trace=True keeps the output samples (result.trace, result.report()).",
          &cli::register_simulate, "simulate")
          .c_str());

  m.def(
      "deadband",
      [](const py::object& gyro, const std::string& method, const py::object& from, const py::object& to,
         const py::object& sweep_rate, const py::object& true_rate, const py::object& table_rate,
         const py::object& span, const py::object& tilt,
         const py::object& block, const py::object& out, const std::optional<std::string>& engine,
         const std::string& strategy,
         bool points, std::optional<std::int64_t> seed, bool allow_long) -> py::object {
        GyroConfig config = gyro_of(gyro);
        apply_seed(config, seed);
        DeadbandArguments t;
        t.method = method;
        t.sweep = {optional_text(from, "--from"), optional_text(to, "--to"), optional_text(sweep_rate, "--sweep-rate")};
        t.true_rate = quantity_text(true_rate, "--true-rate");
        t.table_rate = optional_text(table_rate, "--table-rate");
        t.span = optional_text(span, "--span");
        t.tilt = optional_text(tilt, "--tilt");
        t.block = optional_text(block, "--block");
        t.out = path_text(out);
        check_out(t.out);
        t.engine = engine.value_or("");  // none: the strategy's own (the firmware's the sample engine)
        t.strategy = strategy;
        const DeadbandOptions opt = deadband_options_from(t, config);
        if (t.strategy == "firmware") {
          auto o = std::make_shared<FirmwareOutcome>();
          o->config = config;
          {
            py::gil_scoped_release release;
            o->result = run_firmware_selftest(config, opt);
          }
          return py::cast(o);
        }
        if (t.strategy == "adaptive") {
          auto o = std::make_shared<AdaptiveOutcome>();
          o->config = config;
          {
            py::gil_scoped_release release;
            o->result = run_adaptive_search(config, opt);
          }
          return py::cast(o);
        }
        announce("deadband", check_run_time_consent(opt.method == DeadbandMethod::kInjected ? "--sweep-rate"
                                                                                            : "--table-rate",
                                                    sweep_duration_s(opt) / derive(config).tau_s, opt.engine, config,
                                                    allow_long));
        auto o = std::make_shared<DeadbandOutcome>();
        o->config = config;
        o->points = points;
        {
          py::gil_scoped_release release;
          o->result = run_deadband(config, opt);
        }
        // What the CLI prints on stderr as "foglab deadband: warning: ...", as Python warnings.
        for (const std::string& w : o->result.warnings) {
          if (PyErr_WarnEx(PyExc_RuntimeWarning, ("foglab deadband: " + w).c_str(), 1) != 0) throw py::error_already_set();
        }
        return py::cast(o);
      },
      py::arg("gyro"), py::arg("method") = DeadbandArguments{}.method, py::arg("from_") = py::none(),
      py::arg("to") = py::none(), py::arg("sweep_rate") = py::none(), py::arg("true_rate") = DeadbandArguments{}.true_rate,
      py::arg("table_rate") = py::none(), py::arg("span") = py::none(), py::arg("tilt") = py::none(),
      py::arg("block") = py::none(), py::arg("out") = py::none(),
      py::arg("engine") = py::none(), py::arg("strategy") = DeadbandArguments{}.strategy,
      py::arg("points") = true, py::arg("seed") = py::none(), py::arg("allow_long") = false,
      doc("Measures the dead band: the simulated-rate self-test (method='injected') or the turntable; "
          "strategy='adaptive' returns an AdaptiveSearchResult, strategy='firmware' a FirmwareSelftestResult (the "
          "self-test firmware in the loop). points=False is --no-points.",
          &cli::register_deadband, "deadband")
          .c_str());

  m.def(
      "characterize",
      [](const py::object& gyro, int points, std::int64_t taus, const std::string& engine,
         std::optional<std::int64_t> seed, bool allow_long) {
        auto o = std::make_shared<CharacterizeOutcome>();
        o->config = gyro_of(gyro);
        apply_seed(o->config, seed);
        const CharacterizeRun run = characterize_run_from({points, taus, engine});
        // The sample engine runs P x N transit times; the phase engine reads its table per code.
        if (run.engine == EngineKind::kSample) {
          announce("characterize", check_run_time_consent("--taus", static_cast<double>(points) * static_cast<double>(taus),
                                                          run.engine, o->config, allow_long));
        }
        {
          py::gil_scoped_release release;
          o->result = characterize(o->config, run.engine, run.options);
        }
        return o;
      },
      py::arg("gyro"), py::arg("points") = CharacterizeArguments{}.points,
      py::arg("taus") = CharacterizeArguments{}.taus, py::arg("engine") = CharacterizeArguments{}.engine,
      py::arg("seed") = py::none(), py::arg("allow_long") = false,
      doc("Open loop: e(R) at `points` frozen ramp levels and the dead band it predicts.", &cli::register_characterize,
          "characterize")
          .c_str());

  m.def(
      "inject",
      [](const py::object& gyro, const py::object& rate, std::int64_t taus, const std::optional<std::string>& format,
         const py::object& out, std::optional<std::int64_t> seed, const std::string& accumulator_start, bool force) {
        auto o = std::make_shared<InjectOutcome>();
        GyroConfig config = gyro_of(gyro);
        apply_seed(config, seed);
        InjectOptions opt = inject_options_from(
            {quantity_text(rate, "--rate"), taus, format.value_or(""), path_text(out), accumulator_start, force}, config);
        {
          py::gil_scoped_release release;
          if (opt.out_path.empty()) opt.text = [o](std::string_view text) { o->text += text; };
          o->result = run_inject(config, opt);
        }
        return o;
      },
      py::arg("gyro"), py::arg("rate"), py::arg("taus"), py::arg("format") = py::none(), py::arg("out") = py::none(),
      py::arg("seed") = py::none(), py::arg("accumulator_start") = InjectArguments{}.accumulator_start,
      py::arg("force") = false,
      doc("The injector's step sequence (result.text without out=, else written to the file).", &cli::register_inject,
          "inject")
          .c_str());

  m.def(
      "allan",
      [](const py::object& log, const py::object& rate_col, const py::object& time_col, const std::string& units,
         std::optional<double> rate_hz, const py::object& gyro, const py::object& taus, bool modified,
         double confidence, std::optional<std::size_t> max_rows) {
        const AllanOptions opt = allan_options_from({taus_text(taus), modified, confidence});
        std::vector<py::array_t<double>> keep;  // the arrays the reader reads, alive while it runs
        LogOptions lo = log_options(log, rate_col, time_col, py::none(), units, rate_hz, gyro, max_rows, keep);
        if (!max_rows) lo.max_rows = kDefaultAllanMaxRows;
        auto o = std::make_shared<AllanOutcome>();
        o->confidence = confidence;
        py::gil_scoped_release release;
        o->result = analyze_allan_log(lo, opt);
        return o;
      },
      py::arg("log"), py::arg("rate_col") = py::none(), py::arg("time_col") = py::none(),
      py::arg("units") = LogOptions{}.units, py::arg("rate_hz") = py::none(), py::arg("gyro") = py::none(),
      py::arg("taus") = AllanArguments{}.taus, py::arg("modified") = AllanArguments{}.modified,
      py::arg("confidence") = AllanArguments{}.confidence, py::arg("max_rows") = py::none(),
      doc("Overlapping Allan deviation and IEEE 952 noise terms of a log: a file, or arrays (a 1-D array: column "
          "\"0\"; a 2-D array: columns \"0\", \"1\", ...; or a dict of named 1-D arrays), read as a file is: "
          "time_s is the time column when present, else give rate_hz; rate_col and time_col as the CLI's.",
          &cli::register_allan, "allan")
          .c_str());

  m.def(
      "analyze",
      [](const py::object& log, const py::object& rate_col, const py::object& time_col, const py::object& applied_col,
         const std::string& units, std::optional<double> rate_hz, const py::object& gyro, const py::object& profile,
         const std::string& ramp_reset, std::int64_t block, std::optional<std::size_t> max_rows,
         const py::object& angle_col, std::optional<double> latitude) {
        const AnalyzeOptions opt = analyze_options_from({ramp_reset, block});
        auto o = std::make_shared<AnalyzeOutcome>();
        if (!gyro.is_none()) o->gyro = gyro_of(gyro);
        std::vector<py::array_t<double>> keep;
        LogOptions lo = log_options(log, rate_col, time_col, applied_col, units, rate_hz, gyro, max_rows, keep);
        if (!max_rows) lo.max_rows = kDefaultAnalyzeMaxRows;
        lo.profile = path_text(profile);
        lo.angle_col = columns_text(angle_col);
        if (latitude) {
          check_number_in(*latitude, "--latitude", kLatitudeRange);
          lo.latitude_deg = *latitude;
        }
        const GyroConfig* g = o->gyro ? &*o->gyro : nullptr;
        py::gil_scoped_release release;
        o->log = read_sweep_log(lo);
        o->result = analyze_log(o->log, opt, g);
        return o;
      },
      py::arg("log"), py::arg("rate_col") = py::none(), py::arg("time_col") = py::none(),
      py::arg("applied_col") = py::none(), py::arg("units") = LogOptions{}.units, py::arg("rate_hz") = py::none(),
      py::arg("gyro") = py::none(), py::arg("profile") = py::none(),
      py::arg("ramp_reset") = AnalyzeArguments{}.ramp_reset, py::arg("block") = AnalyzeArguments{}.block,
      py::arg("max_rows") = py::none(), py::arg("angle_col") = py::none(), py::arg("latitude") = py::none(),
      doc("Dead band, bias and scale factor from a recorded sweep: a log file, or arrays as allan takes them "
          "(columns time_s, rate_deg_per_h, applied_deg_per_h and resets by default, as in a trace).",
          &cli::register_analyze, "analyze")
          .c_str());

  m.def(
      "board",
      [](const py::object& board, const std::string& procedure, std::optional<int> target, std::optional<int> injector,
         bool all_pairs, int levels, double level_time, const py::object& from, const py::object& to,
         const py::object& sweep_rate, std::optional<std::int64_t> seed) {
        BoardConfig b = load_board_config(path_text(board));
        if (seed) apply_board_seed(b, *seed);
        BoardArguments t;
        t.procedure = procedure;
        t.target = target;
        t.injector = injector;
        t.all_pairs = all_pairs;
        t.levels = levels;
        t.level_time_s = level_time;
        t.sweep = {optional_text(from, "--from"), optional_text(to, "--to"), optional_text(sweep_rate, "--sweep-rate")};
        const BoardRunOptions opt = board_options_from(t, b);
        auto o = std::make_shared<BoardOutcome>();
        py::gil_scoped_release release;
        o->result = run_board(b, opt);
        return o;
      },
      py::arg("board"), py::arg("procedure") = BoardArguments{}.procedure, py::arg("target") = py::none(),
      py::arg("injector") = py::none(), py::arg("all_pairs") = BoardArguments{}.all_pairs,
      py::arg("levels") = BoardArguments{}.levels, py::arg("level_time") = BoardArguments{}.level_time_s,
      py::arg("from_") = py::none(), py::arg("to") = py::none(), py::arg("sweep_rate") = py::none(),
      py::arg("seed") = py::none(),
      doc("A three-axis board (BOARD.toml): the inter-axis crosstalk matrix and each axis's dead band.",
          &cli::register_board, "board")
          .c_str());

  m.def(
      "suppression",
      [](const py::object& gyro, const py::object& methods, const py::object& jump_interval,
         std::optional<double> dither_amplitude, std::optional<double> dither_frequency, const std::string& engine,
         const py::object& settle, const py::object& dwell, const py::object& noise_duration,
         std::optional<std::int64_t> seed, bool allow_long) {
        GyroConfig base = gyro_of(gyro);
        apply_seed(base, seed);
        SuppressionArguments t;
        if (!methods.is_none()) {
          t.methods = columns_text(methods);
          t.methods_given = true;
        }
        t.jump_interval = optional_text(jump_interval, "--jump-interval");
        t.dither_amplitude_rad = dither_amplitude;
        t.dither_frequency_hz = dither_frequency;
        t.engine = engine;
        t.settle = optional_text(settle, "--settle");
        t.dwell = optional_text(dwell, "--dwell");
        t.noise_duration = quantity_text(noise_duration, "--noise-duration");
        const SuppressionCompareOptions opt = suppression_options_from(t, base);
        announce("suppression", check_run_time_consent("--settle, --dwell, --noise-duration",
                                                       suppression_gyro_time_s(base, opt) / derive(base).tau_s,
                                                       opt.eval.engine, base, allow_long));
        auto o = std::make_shared<SuppressionOutcome>();
        py::gil_scoped_release release;
        o->result = run_suppression(base, opt);
        return o;
      },
      py::arg("gyro"), py::arg("methods") = py::none(), py::arg("jump_interval") = py::none(),
      py::arg("dither_amplitude") = py::none(), py::arg("dither_frequency") = py::none(),
      py::arg("engine") = SuppressionArguments{}.engine, py::arg("settle") = py::none(), py::arg("dwell") = py::none(),
      py::arg("noise_duration") = SuppressionArguments{}.noise_duration, py::arg("seed") = py::none(),
      py::arg("allow_long") = false,
      doc("Compares dead-band suppression methods by the injected self-test (methods: a list or a comma-separated "
          "string).",
          &cli::register_suppression, "suppression")
          .c_str());

  m.def(
      "plan",
      [](const py::object& gyro, const py::object& precision, std::optional<std::int64_t> seed) {
        GyroConfig config = gyro_of(gyro);
        apply_seed(config, seed);
        const double p = parse_precision(quantity_text(precision, "--precision"));
        return std::make_shared<PlanOutcome>(PlanOutcome{plan_deadband(config, p)});
      },
      py::arg("gyro"), py::arg("precision") = kDefaultPlanPrecision, py::arg("seed") = py::none(),
      doc("Before any run, what each dead-band method needs on this gyro (closed forms): precision as a fraction "
          "(0.02) or a string (\"2%\").",
          &cli::register_plan, "plan")
          .c_str());

  // The study report (foglab/study.py): a page of foglab's reports from charts given as dicts.
  m.def(
      "_write_report",
      [](const std::string& path, const std::string& command, const std::string& title, const std::string& config_json,
         const std::string& result_json, const py::list& charts) {
        ReportPage page;
        page.command = command;
        page.title = title;
        page.config = nlohmann::ordered_json::parse(config_json);
        page.result = nlohmann::ordered_json::parse(result_json);
        for (const auto& h : charts) {
          const py::dict c = h.cast<py::dict>();
          Chart chart = make_chart(c["id"].cast<std::string>(), c["title"].cast<std::string>(),
                                   c["x_label"].cast<std::string>(), c["y_label"].cast<std::string>());
          chart.x = c["x"].cast<std::vector<double>>();
          if (c.contains("log_x")) chart.log_x = c["log_x"].cast<bool>();
          if (c.contains("log_y")) chart.log_y = c["log_y"].cast<bool>();
          if (c.contains("caption")) chart.caption = c["caption"].cast<std::string>();
          for (const auto& sh : c["series"]) {
            const py::dict s = sh.cast<py::dict>();
            chart.add(s["label"].cast<std::string>(), s["y"].cast<std::vector<double>>(),
                      s.contains("style") ? s["style"].cast<std::string>() : "line");
          }
          if (c.contains("shades")) {
            for (const auto& sh : c["shades"]) {
              const py::dict s = sh.cast<py::dict>();
              chart.shades.push_back({s["from"].cast<double>(), s["to"].cast<double>(), s["label"].cast<std::string>()});
            }
          }
          page.charts.push_back(std::move(chart));
        }
        check_report_path(path);
        py::gil_scoped_release release;
        write_report(path, page);
      },
      py::arg("path"), py::arg("command"), py::arg("title"), py::arg("config_json"), py::arg("result_json"),
      py::arg("charts"));
}
