#include "foglab/config/load_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <type_traits>
#include <vector>

#include <toml++/toml.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/did_you_mean.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/input_file.hpp"
#include "foglab/core/safe_text.hpp"
#include "foglab/config/crosstalk_table_csv.hpp"
#include "foglab/config/derived.hpp"

namespace foglab {
namespace {

std::string fmt_bound(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// The visitor that fills a section struct from its TOML table.
class TomlLoader {
 public:
  TomlLoader(const toml::table* table, std::string_view section, const std::string& file, long section_line,
             const std::string& base_dir)
      : table_(table), section_(section), file_(file), section_line_(section_line), base_dir_(base_dir) {}

  template <class T>
  void operator()(std::string_view key, T& value, const FieldInfo& info) {
    const toml::node* node = table_ ? table_->get(key) : nullptr;
    const std::string qkey = std::string(section_) + "." + std::string(key);
    if (node == nullptr) {
      if (info.required) throw InputError(located_message(file_, section_line_, qkey, "required key is missing"));
      return;
    }
    const long line = static_cast<long>(node->source().begin.line);
    auto fail = [&](const std::string& msg) { throw InputError(located_message(file_, line, qkey, msg)); };

    if constexpr (std::is_same_v<T, bool>) {
      if (!node->is_boolean()) fail("expected true or false");
      value = **node->as_boolean();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!node->is_string()) fail("expected a string");
      value = **node->as_string();
      if (info.is_path && !value.empty()) {
        std::filesystem::path p(value);
        if (p.is_relative()) p = std::filesystem::path(base_dir_) / p;
        value = p.lexically_normal().string();
      }
    } else if constexpr (std::is_enum_v<T>) {
      if (!node->is_string()) fail("expected a string");
      const std::string text = **node->as_string();
      std::string choices;
      for (const auto& [name, v] : enum_names(T{})) {
        if (name == text) {
          value = v;
          return;
        }
        choices += (choices.empty() ? "" : ", ") + std::string("\"") + std::string(name) + "\"";
      }
      fail("\"" + printable(text, kQuotedFieldBytes) + "\" is not one of " + choices);
    } else if constexpr (std::is_integral_v<T>) {
      if (!node->is_integer()) fail("expected an integer");
      const std::int64_t x = **node->as_integer();
      check_range(static_cast<double>(x), info, fail);
      value = static_cast<T>(x);
    } else {
      static_assert(std::is_same_v<T, double>);
      double x = 0.0;
      if (node->is_integer()) x = static_cast<double>(**node->as_integer());
      else if (node->is_floating_point()) x = **node->as_floating_point();
      else fail("expected a number");
      if (!std::isfinite(x)) fail("must be finite");
      check_range(x, info, fail);
      value = x;
    }
  }

 private:
  template <class Fail>
  static void check_range(double x, const FieldInfo& info, Fail&& fail) {
    const bool low = info.min_open ? !(x > info.min) : !(x >= info.min);
    const bool high = info.max_open ? !(x < info.max) : !(x <= info.max);
    if (low || high) {
      fail("value " + fmt_bound(x) + " is out of range " + (info.min_open ? "(" : "[") + fmt_bound(info.min) + ", " +
           fmt_bound(info.max) + (info.max_open ? ")" : "]"));
    }
  }

  const toml::table* table_;
  std::string_view section_;
  const std::string& file_;
  long section_line_;
  const std::string& base_dir_;
};

// The key names a section's visitor knows, in visiting order.
template <class S>
std::vector<std::string> field_names(S section) {
  std::vector<std::string> names;
  auto name = [&](std::string_view key, auto&, const FieldInfo&) { names.emplace_back(key); };
  section.visit(name);
  return names;
}

// Every unknown section and key, before any value is read: a misspelt required key ("coil_lenght_m") is reported as
// the unknown key it is, with the name it was meant to be, not as the required key that is then missing.
void reject_unknown_names(const toml::table& root, const std::string& file) {
  std::vector<std::string> sections{"name"};
  GyroConfig defaults;
  defaults.for_each_section([&](auto& section) {
    using S = std::remove_reference_t<decltype(section)>;
    sections.emplace_back(S::kSection);
    const toml::node* node = root.get(S::kSection);
    const toml::table* table = node ? node->as_table() : nullptr;
    if (table == nullptr) return;
    const std::vector<std::string> keys = field_names(section);
    for (const auto& [key, value] : *table) {
      if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
      throw InputError(located_message(file, static_cast<long>(value.source().begin.line),
                                       std::string(S::kSection) + "." + std::string(key.str()),
                                       "unknown key" + did_you_mean(key.str(), keys)));
    }
  });
  for (const auto& [key, node] : root) {
    if (std::find(sections.begin(), sections.end(), key.str()) != sections.end()) continue;
    // A section key written at the top level ("k = 1.6e-7" before any [section]) names its section.
    std::string hint = did_you_mean(key.str(), sections);
    if (hint.empty()) {
      defaults.for_each_section([&](auto& section) {
        using S = std::remove_reference_t<decltype(section)>;
        const std::vector<std::string> keys = field_names(section);
        if (hint.empty() && std::find(keys.begin(), keys.end(), key.str()) != keys.end()) {
          hint = " (a key of [" + std::string(S::kSection) + "])";
        }
      });
    }
    throw InputError(located_message(file, static_cast<long>(node.source().begin.line), std::string(key.str()),
                                     "unknown section or key" + hint));
  }
}

GyroConfig from_table(const toml::table& root, const std::string& file, const std::string& base_dir) {
  reject_unknown_names(root, file);
  GyroConfig config;
  config.source_file = file;

  if (const toml::node* name = root.get("name")) {
    if (!name->is_string()) {
      throw InputError(located_message(file, static_cast<long>(name->source().begin.line), "name",
                                       "expected a string"));
    }
    config.name = **name->as_string();
  }

  config.for_each_section([&](auto& section) {
    using S = std::remove_reference_t<decltype(section)>;
    const std::string sname(S::kSection);
    const toml::node* node = root.get(sname);
    const toml::table* table = nullptr;
    long line = 0;
    if (node != nullptr) {
      table = node->as_table();
      line = static_cast<long>(node->source().begin.line);
      if (table == nullptr) throw InputError(located_message(file, line, sname, "expected a [" + sname + "] table"));
    }
    TomlLoader loader(table, S::kSection, file, line, base_dir);
    section.visit(loader);
    if (table != nullptr) {
      config.source_lines[sname] = line;
      for (const auto& [key, value] : *table) {
        config.source_lines[sname + "." + std::string(key.str())] = static_cast<long>(value.source().begin.line);
      }
    }
  });

  if (config.crosstalk.model == CrosstalkModel::kTable) {
    long line = 0;
    if (const toml::node* xt = root.get("crosstalk")) {
      const toml::node* t = xt->as_table()->get("table");
      if (t == nullptr) t = xt->as_table()->get("model");
      line = static_cast<long>(t->source().begin.line);
    }
    if (config.crosstalk.table.empty()) {
      throw InputError(located_message(file, line, "crosstalk.table", "model \"table\" needs a table file"));
    }
    try {
      config.table_data = read_crosstalk_table_csv(config.crosstalk.table);
    } catch (const InputError& e) {
      throw InputError(located_message(file, line, "crosstalk.table", e.what()));
    }
  }
  validate_config(config);
  return config;
}

}  // namespace

void validate_config(const GyroConfig& config) {
  const std::string& f = config.source_file;
  if (config.sample.skip_samples >= config.sample.samples_per_tau / 2) {
    throw InputError(located_message(f, config.line_of("sample.skip_samples"), "sample.skip_samples",
                                     "must be less than half of sample.samples_per_tau (each tau holds two slots)"));
  }
  if (config.suppression.method == SuppressionMethod::kRandomWalkModulation &&
      config.sample.modulation == Modulation::kFourState) {
    throw InputError(located_message(f, config.line_of("suppression.method"), "suppression.method",
                                     "random-walk-modulation replaces sample.modulation, which is \"four-state\": "
                                     "choose one"));
  }
  if (config.crosstalk.model == CrosstalkModel::kTable && config.table_data.error_rad.size() < 2) {
    throw InputError(located_message(f, config.line_of("crosstalk.table"), "crosstalk.table", "a table needs at least two rows"));
  }
  // The loop's error must stay inside the interferometer's unambiguous (-pi, pi): white phase noise of sigma_w per
  // transit time leaves it with P < 1.3e-15 per step (8 sigma) only while sigma_w <= pi / 8.
  const DerivedQuantities d = derive(config);
  if (!(d.phase_noise_rad_per_tau <= kMaxPhaseNoiseRadPerTau)) {
    const double max_arw = config.noise.arw_deg_per_sqrt_h * kMaxPhaseNoiseRadPerTau / d.phase_noise_rad_per_tau;
    std::ostringstream os;
    os.precision(3);
    os << config.noise.arw_deg_per_sqrt_h << " deg/sqrt(h) is a phase noise of " << d.phase_noise_rad_per_tau
       << " rad per transit time on this gyro; above pi/8 the loop's error leaves the interferometer's unambiguous "
          "range (at most "
       << max_arw << " deg/sqrt(h) here)";
    throw InputError(located_message(f, config.line_of("noise.arw_deg_per_sqrt_h"), "noise.arw_deg_per_sqrt_h", os.str()));
  }
}

GyroConfig parse_gyro_config(std::string_view toml_text, const std::string& source_name,
                             const std::string& base_dir) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(located_message(source_name, static_cast<long>(e.source().begin.line), "",
                                     std::string(e.description())));
  }
  return from_table(root, source_name, base_dir);
}

GyroConfig load_gyro_config(const std::string& path) {
  const std::string text = read_bounded_file(path, "config file", kMaxConfigFileBytes);
  return parse_gyro_config(text, path, folder_of(path));
}

}  // namespace foglab
