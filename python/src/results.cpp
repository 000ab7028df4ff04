#include "results.hpp"

#include <memory>

#include <pybind11/numpy.h>

#include "foglab/config/derived.hpp"
#include "foglab/io/json_check.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/io/result_text.hpp"
#include "foglab/report/command_reports.hpp"
#include "foglab/report/report_page.hpp"
#include "foglab/report/simulate_charts.hpp"

namespace foglab::python {
namespace {

// A read-only numpy view of `count` values of type T from `first`, `stride` bytes apart, kept alive by `owner`.
template <class T>
py::array view(const T* first, std::size_t count, std::size_t stride, py::handle owner) {
  static const T empty{};
  py::array a(py::dtype::of<T>(), {count}, {stride}, count ? first : &empty, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}
template <class T>
py::array view(const std::vector<T>& v, py::handle owner) {
  return view(v.data(), v.size(), sizeof(T), owner);
}

nlohmann::ordered_json outcome_json(const DeadbandOutcome& o) {
  nlohmann::ordered_json j = to_json(o.result);
  if (!o.points) j.erase("points");
  return j;
}
template <class O>
nlohmann::ordered_json outcome_json(const O& o) {
  return to_json(o.result);
}

// A path argument: str or os.PathLike.
// A report path argument (str or os.PathLike), its folder checked as the CLI checks --report.
std::string fs_path(const py::object& p) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>();
  check_report_path(path);
  return path;
}


// The class of one result kind: to_dict, summary, and (where given) report and trace.
template <class O>
py::class_<O, std::shared_ptr<O>> bind_outcome(py::module_& m, const char* name, const char* doc) {
  py::class_<O, std::shared_ptr<O>> c(m, name, doc, py::dynamic_attr());
  c.def("to_dict", [](const O& o) { return json_to_py(outcome_json(o)); },
        "The result as a dict: exactly the JSON object the CLI prints with --json (same keys, order and units).");
  c.def("summary", [](const O& o) { return summary_text(o.result); }, "The CLI's text summary of the result.");
  return c;
}

// The trace of a sweep record (deadband) or a log (analyze) as numpy views.
py::dict record_views(const SweepRecord& r, py::handle owner) {
  py::dict d;
  d["time_s"] = view(r.time_s, owner);
  d["input_rad_per_s"] = view(r.input_rad_per_s, owner);
  d["output_rad_per_s"] = view(r.output_rad_per_s, owner);
  d["resets"] = view(r.resets, owner);
  return d;
}

// An Allan curve's columns: strided views into the vector of AllanPoint.
py::dict curve_views(const std::vector<AllanPoint>& c, py::handle owner) {
  py::dict d;
  const AllanPoint* p = c.data();
  const std::size_t n = c.size();
  constexpr std::size_t s = sizeof(AllanPoint);
  d["tau_s"] = view(&p->tau_s, n, s, owner);
  d["deviation_deg_per_h"] = view(&p->deviation, n, s, owner);
  d["lower_deg_per_h"] = view(&p->lower, n, s, owner);
  d["upper_deg_per_h"] = view(&p->upper, n, s, owner);
  d["edf"] = view(&p->edf, n, s, owner);
  d["cluster_size"] = view(&p->m, n, s, owner);
  return d;
}

}  // namespace

void SimulateTrace::reserve(std::size_t n) {
  for (auto* v : {&time_s, &rate_rad_per_s, &input_rad_per_s, &injected_rad_per_s, &ramp_phase_rad}) v->reserve(n);
  resets.reserve(n);
  net_resets.reserve(n);
  wraps.reserve(n);
}

void SimulateTrace::add(const OutputSample& s) {
  time_s.push_back(s.time_s);
  rate_rad_per_s.push_back(s.rate_rad_per_s);
  input_rad_per_s.push_back(s.input_rad_per_s);
  injected_rad_per_s.push_back(s.injected_rad_per_s);
  ramp_phase_rad.push_back(s.ramp_phase_rad);
  resets.push_back(s.resets);
  net_resets.push_back(s.net_resets);
  wraps.push_back(s.wraps);
}

OutputSample SimulateTrace::at(std::size_t i) const {
  OutputSample s{time_s[i], rate_rad_per_s[i], input_rad_per_s[i], injected_rad_per_s[i], ramp_phase_rad[i],
                 resets[i], net_resets[i]};
  s.wraps = wraps[i];
  return s;
}

py::object json_to_py(const nlohmann::ordered_json& j) {
  check_finite_json(j);
  return py::module_::import("json").attr("loads")(j.dump());
}

void bind_results(py::module_& m) {
  const char* report_doc = "Writes the HTML report the CLI's --report writes for the same run (one offline page).";
  bind_outcome<SimulateOutcome>(m, "SimulateResult", "The result of foglab.simulate (foglab simulate --json).")
      .def("report",
           [](const SimulateOutcome& o, const py::object& path) {
             if (!o.trace) throw InputError("report: this run kept no trace: simulate(..., trace=True)");
             const DerivedQuantities d = derive(o.config);
             SimulateCharts charts(o.result.steps / d.steps_per_output, static_cast<double>(o.result.steps) * d.tau_s);
             for (std::size_t i = 0; i < o.trace->size(); ++i) charts.add(o.trace->at(i));
             write_simulate_report(fs_path(path), o.config, outcome_json(o), charts.charts());
           },
           py::arg("path"), report_doc)
      .def_property_readonly(
          "trace",
          [](py::object self) -> py::object {
            const auto& o = self.cast<const SimulateOutcome&>();
            if (!o.trace) return py::none();
            const SimulateTrace& t = *o.trace;
            py::dict d;
            d["time_s"] = view(t.time_s, self);
            d["rate_rad_per_s"] = view(t.rate_rad_per_s, self);
            d["input_rad_per_s"] = view(t.input_rad_per_s, self);
            d["injected_rad_per_s"] = view(t.injected_rad_per_s, self);
            d["ramp_phase_rad"] = view(t.ramp_phase_rad, self);
            d["resets"] = view(t.resets, self);
            d["net_resets"] = view(t.net_resets, self);
            d["wraps"] = view(t.wraps, self);
            return py::object(std::move(d));
          },
          "The output samples (time_s, rate_rad_per_s, input_rad_per_s, injected_rad_per_s, ramp_phase_rad, resets, "
          "net_resets) as read-only numpy arrays sharing the C++ vectors' memory; None with trace=False.");
  bind_outcome<DeadbandOutcome>(m, "DeadbandResult", "The result of foglab.deadband (foglab deadband --json).")
      .def("report",
           [](const DeadbandOutcome& o, const py::object& path) {
             write_deadband_report(fs_path(path), o.config, o.result, outcome_json(o));
           },
           py::arg("path"), report_doc)
      .def_property_readonly(
          "trace", [](py::object self) { return record_views(self.cast<const DeadbandOutcome&>().result.record, self); },
          "The sweep's block means (time_s, input_rad_per_s, output_rad_per_s, resets) as read-only numpy views.");
  bind_outcome<AdaptiveOutcome>(m, "AdaptiveSearchResult",
                                "The result of foglab.deadband(strategy='adaptive') (foglab deadband --strategy "
                                "adaptive --json).")
      .def("report",
           [](const AdaptiveOutcome& o, const py::object& path) {
             write_adaptive_search_report(fs_path(path), o.config, o.result, outcome_json(o));
           },
           py::arg("path"), report_doc);
  bind_outcome<FirmwareOutcome>(m, "FirmwareSelftestResult",
                                "The result of foglab.deadband(strategy='firmware') (foglab deadband --strategy "
                                "firmware --json).")
      .def("report",
           [](const FirmwareOutcome& o, const py::object& path) {
             write_firmware_selftest_report(fs_path(path), o.config, outcome_json(o));
           },
           py::arg("path"), report_doc);
  bind_outcome<CharacterizeOutcome>(m, "CharacterizeResult",
                                    "The result of foglab.characterize (foglab characterize --json).")
      .def("report",
           [](const CharacterizeOutcome& o, const py::object& path) {
             write_characterize_report(fs_path(path), o.config, o.result, outcome_json(o));
           },
           py::arg("path"), report_doc)
      .def_property_readonly(
          "trace",
          [](py::object self) {
            const Characterization& c = self.cast<const CharacterizeOutcome&>().result;
            py::dict d;
            d["ramp_phase_rad"] = view(c.ramp_phase_rad, self);
            d["error_rad"] = view(c.error_rad, self);
            d["gain_signal_rad"] = view(c.gain_signal_rad, self);
            return d;
          },
          "e(R): ramp_phase_rad, error_rad (and gain_signal_rad) as read-only numpy views.");
  bind_outcome<InjectOutcome>(m, "InjectResult", "The result of foglab.inject (foglab inject --json).")
      .def_property_readonly(
          "text", [](const InjectOutcome& o) { return o.text; },
          "The step sequence as the CLI prints it without --out ('' when written to a file).");
  bind_outcome<AllanOutcome>(m, "AllanResult", "The result of foglab.allan (foglab allan --json).")
      .def("report",
           [](const AllanOutcome& o, const py::object& path) {
             write_allan_report(fs_path(path), o.result, o.confidence, outcome_json(o));
           },
           py::arg("path"), report_doc)
      .def_property_readonly(
          "trace",
          [](py::object self) -> py::object {
            const AllanLogResult& r = self.cast<const AllanOutcome&>().result;
            if (r.axes.empty()) return py::none();
            return curve_views(r.axes.front().adev, self);
          },
          "The first column's Allan curve (tau_s, deviation_deg_per_h, lower/upper_deg_per_h, edf, cluster_size) as "
          "read-only numpy views.")
      .def_property_readonly(
          "traces",
          [](py::object self) {
            py::list l;
            for (const AllanAxisResult& a : self.cast<const AllanOutcome&>().result.axes) l.append(curve_views(a.adev, self));
            return l;
          },
          "Every column's Allan curve, as `trace`.");
  bind_outcome<AnalyzeOutcome>(m, "AnalyzeResult", "The result of foglab.analyze (foglab analyze --json).")
      .def("report",
           [](const AnalyzeOutcome& o, const py::object& path) {
             write_analyze_report(fs_path(path), o.log, o.result, o.gyro ? &*o.gyro : nullptr, outcome_json(o));
           },
           py::arg("path"), report_doc)
      .def_property_readonly(
          "trace",
          [](py::object self) {
            const SweepLog& l = self.cast<const AnalyzeOutcome&>().log;
            py::dict d;
            d["time_s"] = view(l.time_s, self);
            d["applied_rad_per_s"] = view(l.applied_rad_per_s, self);
            d["output_rad_per_s"] = view(l.output_rad_per_s, self);
            d["resets"] = view(l.resets, self);
            return d;
          },
          "The log's samples as analysed (time_s, applied_rad_per_s, output_rad_per_s, resets) as read-only numpy "
          "views.");
  bind_outcome<BoardOutcome>(m, "BoardResult", "The result of foglab.board (foglab board --json).");
  bind_outcome<SuppressionOutcome>(m, "SuppressionResult",
                                   "The result of foglab.suppression (foglab suppression --json).");
  bind_outcome<PlanOutcome>(m, "PlanResult", "The result of foglab.plan (foglab plan --json).");
  bind_outcome<InfoOutcome>(m, "GyroInfo", "Gyro.info(): derived quantities and the closed-form dead band (foglab "
                                           "info --json).");
}

}  // namespace foglab::python
