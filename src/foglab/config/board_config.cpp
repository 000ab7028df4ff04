#include "foglab/config/board_config.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <toml++/toml.h>

#include "foglab/config/crosstalk_table_csv.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/did_you_mean.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/input_file.hpp"

namespace foglab {
namespace {

constexpr double kMaxCrossK = 0.05;  // the single-axis bound on k, for every term

long line_of(const toml::node& n) { return static_cast<long>(n.source().begin.line); }

Matrix3 read_matrix(const toml::node& node, const std::string& file) {
  const std::string key = "crosstalk.matrix_k";
  const toml::array* rows = node.as_array();
  if (rows == nullptr || rows->size() != kBoardAxes) {
    throw InputError(located_message(file, line_of(node), key, "expected a 3x3 array (three rows of three numbers)"));
  }
  Matrix3 m{};
  for (int i = 0; i < kBoardAxes; ++i) {
    const toml::node& row_node = *rows->get(static_cast<std::size_t>(i));
    const toml::array* row = row_node.as_array();
    if (row == nullptr || row->size() != kBoardAxes) {
      throw InputError(located_message(file, line_of(row_node), key,
                                       "row " + std::to_string(i) + ": expected three numbers"));
    }
    for (int j = 0; j < kBoardAxes; ++j) {
      const toml::node& x = *row->get(static_cast<std::size_t>(j));
      const std::string where = key + "[" + std::to_string(i) + "][" + std::to_string(j) + "]";
      double v = 0.0;
      if (x.is_integer()) v = static_cast<double>(**x.as_integer());
      else if (x.is_floating_point()) v = **x.as_floating_point();
      else throw InputError(located_message(file, line_of(x), where, "expected a number"));
      if (!std::isfinite(v)) throw InputError(located_message(file, line_of(x), where, "must be finite"));
      // Either sign, the diagonal too: a self term k_ii < 0 locks across the wrap (loop/lock_theory.hpp).
      if (!(v >= -kMaxCrossK && v <= kMaxCrossK)) {
        std::ostringstream os;
        os << "value " << v << " is out of range [" << -kMaxCrossK << ", " << kMaxCrossK << "]";
        throw InputError(located_message(file, line_of(x), where, os.str()));
      }
      m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = v;
    }
  }
  return m;
}

// The axis file's self term against the diagonal (see the header).
void reconcile_self_term(GyroConfig& axis, double& k_ii, const std::string& file, long line, int i) {
  const std::string key = "crosstalk.matrix_k[" + std::to_string(i) + "][" + std::to_string(i) + "]";
  const std::string who = "axis " + std::to_string(i) + " (" + axis.source_file + ")";
  CrosstalkParams& xt = axis.crosstalk;
  switch (xt.model) {
    case CrosstalkModel::kNone:
      if (k_ii != 0.0) {
        xt.model = CrosstalkModel::kLinear;
        xt.k = k_ii;
      }
      return;
    case CrosstalkModel::kLinear:
      if (std::abs(k_ii - xt.k) > 1e-9 * std::max(std::abs(xt.k), std::abs(k_ii))) {
        std::ostringstream os;
        os << "the self term " << k_ii << " contradicts " << who << ", whose [crosstalk] k is " << xt.k
           << " (give the same value, or model = \"none\" in the axis file)";
        throw InputError(located_message(file, line, key, os.str()));
      }
      return;
    case CrosstalkModel::kSine:
    case CrosstalkModel::kTable:
      if (k_ii != 0.0) {
        throw InputError(located_message(file, line, key,
                                         "must be 0: the self term of " + who + " is its own \"" +
                                             std::string(enum_to_name(xt.model)) + "\" model"));
      }
      return;
    case CrosstalkModel::kCircuit:
      throw InputError(located_message(file, line, key,
                                       who + " has \"circuit\" crosstalk, which the board's phase engine cannot run"));
  }
}

// [[crosstalk.pair]] entries: axis, dac, table (see the header).
void read_pair_tables(const toml::node& node, const std::string& file, const std::string& base_dir, BoardConfig& b) {
  const toml::array* list = node.as_array();
  if (list == nullptr || !list->is_array_of_tables()) {
    throw InputError(located_message(file, line_of(node), "crosstalk.pair", "expected [[crosstalk.pair]] tables"));
  }
  for (const toml::node& entry : *list) {
    const toml::table& t = *entry.as_table();
    const long line = line_of(entry);
    for (const auto& [key, value] : t) {
      const std::string k(key.str());
      if (k != "axis" && k != "dac" && k != "table") {
        throw InputError(located_message(file, line_of(value), "crosstalk.pair." + k,
                                         "unknown key" + did_you_mean(k, {"axis", "dac", "table"})));
      }
    }
    auto axis_index = [&](const char* key) {
      const toml::node* n = t.get(key);
      const std::string q = std::string("crosstalk.pair.") + key;
      if (n == nullptr) throw InputError(located_message(file, line, q, "required key is missing"));
      if (!n->is_integer() || **n->as_integer() < 0 || **n->as_integer() >= kBoardAxes) {
        throw InputError(located_message(file, line_of(*n), q, "expected an axis: 0, 1 or 2"));
      }
      return static_cast<std::size_t>(**n->as_integer());
    };
    const std::size_t i = axis_index("axis");
    const std::size_t j = axis_index("dac");
    if (i == j) {
      throw InputError(located_message(file, line, "crosstalk.pair",
                                       "a pair needs two axes: the self term belongs to the axis file"));
    }
    const toml::node* tn = t.get("table");
    if (tn == nullptr || !tn->is_string()) {
      throw InputError(located_message(file, tn ? line_of(*tn) : line, "crosstalk.pair.table", "expected a file name"));
    }
    std::filesystem::path path(**tn->as_string());
    if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
    const std::string key = "crosstalk.pair[" + std::to_string(i) + "][" + std::to_string(j) + "]";
    if (b.has_pair_table(i, j)) throw InputError(located_message(file, line, key, "given twice"));
    if (b.matrix_k[i][j] != 0.0) {
      throw InputError(located_message(file, line, key,
                                       "has a table: matrix_k[" + std::to_string(i) + "][" + std::to_string(j) +
                                           "] must be 0 (one description of the term)"));
    }
    try {
      b.pair_table[i][j] = read_crosstalk_table_csv(path.lexically_normal().string());
    } catch (const InputError& e) {
      throw InputError(located_message(file, line_of(*tn), "crosstalk.pair.table", e.what()));
    }
    if (b.pair_table[i][j].error_rad.size() < 2) {
      throw InputError(located_message(file, line_of(*tn), "crosstalk.pair.table", "a table needs at least two rows"));
    }
    b.pair_table_file[i][j] = path.lexically_normal().string();
  }
}

// axes = ["x.toml", "y.toml", "z.toml"]: three gyro configs, relative paths from the board file's folder.
void read_axes(const toml::node& axes, const std::string& file, const std::string& base_dir, BoardConfig& b) {
  const toml::array* list = axes.as_array();
  if (list == nullptr || list->size() != kBoardAxes) {
    throw InputError(located_message(file, line_of(axes), "axes", "expected three gyro config paths"));
  }
  for (int i = 0; i < kBoardAxes; ++i) {
    const toml::node& p = *list->get(static_cast<std::size_t>(i));
    const std::string key = "axes[" + std::to_string(i) + "]";
    if (!p.is_string()) throw InputError(located_message(file, line_of(p), key, "expected a string"));
    std::filesystem::path path(**p.as_string());
    if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
    const std::string resolved = path.lexically_normal().string();
    std::error_code ec;  // a symlink loop or a bad path is this message, not a filesystem_error
    if (!std::filesystem::is_regular_file(resolved, ec)) {
      throw InputError(located_message(file, line_of(p), key, "cannot open the axis config " + resolved));
    }
    b.axis_paths[static_cast<std::size_t>(i)] = resolved;
    b.axes[static_cast<std::size_t>(i)] = load_gyro_config(resolved);  // its errors name the axis file
  }
}

}  // namespace

BoardConfig parse_board_config(std::string_view toml_text, const std::string& file, const std::string& base_dir) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(located_message(file, static_cast<long>(e.source().begin.line), "", std::string(e.description())));
  }
  BoardConfig b;
  b.source_file = file;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "name" && k != "axes" && k != "crosstalk") {
      throw InputError(located_message(file, line_of(node), k,
                                       "unknown section or key" + did_you_mean(k, {"name", "axes", "crosstalk"})));
    }
  }
  if (const toml::node* name = root.get("name")) {
    if (!name->is_string()) throw InputError(located_message(file, line_of(*name), "name", "expected a string"));
    b.name = **name->as_string();
  }

  const toml::node* axes = root.get("axes");
  if (axes == nullptr) throw InputError(located_message(file, 0, "axes", "required key is missing"));
  read_axes(*axes, file, base_dir, b);

  const toml::node* xt_node = root.get("crosstalk");
  if (xt_node == nullptr) throw InputError(located_message(file, 0, "crosstalk", "required section is missing"));
  const toml::table* xt = xt_node->as_table();
  if (xt == nullptr) throw InputError(located_message(file, line_of(*xt_node), "crosstalk", "expected a table"));
  for (const auto& [key, node] : *xt) {
    const std::string k(key.str());
    if (k != "matrix_k" && k != "source" && k != "pair") {
      throw InputError(located_message(file, line_of(node), "crosstalk." + k,
                                       "unknown key" + did_you_mean(k, {"matrix_k", "source", "pair"})));
    }
  }
  const toml::node* mk = xt->get("matrix_k");
  if (mk == nullptr) throw InputError(located_message(file, line_of(*xt_node), "crosstalk.matrix_k", "required key is missing"));
  b.matrix_k = read_matrix(*mk, file);

  // The crosstalk source: the board's, which every axis file must agree with.
  b.source = b.axes[0].crosstalk.source;
  long source_line = line_of(*xt_node);
  if (const toml::node* s = xt->get("source")) {
    source_line = line_of(*s);
    const std::string text = s->is_string() ? std::string(**s->as_string()) : "";
    bool found = false;
    for (const auto& [n, v] : kCrosstalkSourceNames) {
      if (n == text) {
        b.source = v;
        found = true;
      }
    }
    if (!found) {
      throw InputError(located_message(file, source_line, "crosstalk.source", "expected \"feedback\" or \"drive\""));
    }
  }

  if (const toml::node* pairs = xt->get("pair")) read_pair_tables(*pairs, file, base_dir, b);

  const int bits = b.axes[0].loop.ramp_bits;
  for (int i = 0; i < kBoardAxes; ++i) {
    GyroConfig& a = b.axes[static_cast<std::size_t>(i)];
    const std::string who = "axis " + std::to_string(i) + " (" + a.source_file + ")";
    if (a.loop.ramp_bits != bits) {
      throw InputError(located_message(file, line_of(*axes), "axes",
                                       who + " has ramp_bits " + std::to_string(a.loop.ramp_bits) + ", axis 0 has " +
                                           std::to_string(bits) + ": one board has one DAC type"));
    }
    if (a.crosstalk.source != b.source) {
      throw InputError(located_message(file, source_line, "crosstalk.source",
                                       who + " says source = \"" + std::string(enum_to_name(a.crosstalk.source)) +
                                           "\", the board \"" + std::string(enum_to_name(b.source)) + "\""));
    }
    if (a.injector.crosstalk_k != 0.0) {
      throw InputError(located_message(file, line_of(*axes), "axes",
                                       who + " sets [injector] crosstalk_k: on the board the injecting DAC's "
                                             "crosstalk is matrix_k's term"));
    }
    if (a.injector.dac_range != InjectorDacRange::kUnipolar) {
      throw InputError(located_message(file, line_of(*axes), "axes",
                                       who + " sets [injector] dac_range: on the board the injecting DAC is an "
                                             "axis DAC, its code range the axis's ramp"));
    }
    if (a.suppression.method != SuppressionMethod::kNone) {
      throw InputError(located_message(file, line_of(*axes), "axes",
                                       who + " sets [suppression] method = \"" +
                                           std::string(enum_to_name(a.suppression.method)) +
                                           "\": the board engine runs no suppression method"));
    }
    auto& k_ii = b.matrix_k[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)];
    reconcile_self_term(a, k_ii, file, line_of(*mk), i);
  }
  return b;
}

BoardConfig load_board_config(const std::string& path) {
  const std::string text = read_bounded_file(path, "board file", kMaxConfigFileBytes);
  return parse_board_config(text, path, folder_of(path));
}

}  // namespace foglab
