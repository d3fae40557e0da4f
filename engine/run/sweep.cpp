#include "engine/run/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "engine/run/csv.hpp"
#include "engine/scenario/scenario.hpp"

namespace bcisim::run {
namespace fs = std::filesystem;
using scenario::Origin;
using scenario::ScenarioError;

namespace {

// A typo in a --grid (an extra digit in a value count) should not start a million runs.
constexpr std::size_t kMaxPoints = 100000;
// Point directory names are capped well below NAME_MAX (255); the index prefix keeps them unique.
constexpr std::size_t kMaxDirNameLength = 120;

std::string grid_option_name(int index) { return "--grid[" + std::to_string(index) + "]"; }
std::string set_option_name(std::size_t index) { return "--set[" + std::to_string(index) + "]"; }

// Splits "v1,v2,..." at commas that are outside brackets, braces and quotes. Each piece is
// trimmed of spaces; its 1-based column is first_column + its offset in `text`.
struct Piece {
  std::string text;
  int column = 0;
};
std::vector<Piece> split_values(std::string_view text, int first_column) {
  std::vector<Piece> pieces;
  int depth = 0;
  char quote = 0;
  std::size_t start = 0;
  auto flush = [&](std::size_t end) {
    std::size_t b = start;
    std::size_t e = end;
    while (b < e && text[b] == ' ') ++b;
    while (e > b && text[e - 1] == ' ') --e;
    pieces.push_back(Piece{std::string(text.substr(b, e - b)), first_column + static_cast<int>(b == e ? start : b)});
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote != 0) {
      if (c == '\\' && quote == '"') ++i;  // an escaped character inside "..."
      else if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      flush(i);
      start = i + 1;
    }
  }
  flush(text.size());
  return pieces;
}

GridAxis parse_axis(std::string_view text, int index) {
  const std::string file = grid_option_name(index);
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) {
    throw ScenarioError(Origin{file, 1, 1}, "", "key.path=v1,v2,...", "\"" + std::string(text) + "\" (no '=')");
  }
  const std::string_view key = text.substr(0, equals);
  if (key.empty()) throw ScenarioError(Origin{file, 1, 1}, "", "a key path before '='", "nothing");
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    const std::size_t end = dot == std::string_view::npos ? key.size() : dot;
    if (end == start) {
      throw ScenarioError(Origin{file, 1, static_cast<int>(start) + 1}, std::string(key), "a key name between dots",
                          "an empty path segment");
    }
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }

  GridAxis axis;
  axis.key = std::string(key);
  axis.option_index = index;
  const int values_column = static_cast<int>(equals) + 2;
  const std::string_view values = text.substr(equals + 1);
  if (values.find_first_not_of(' ') == std::string_view::npos) {
    throw ScenarioError(Origin{file, 1, values_column}, axis.key, "at least one value after '=' (v1,v2,...)", "nothing");
  }
  for (Piece& p : split_values(values, values_column)) {
    if (p.text.empty()) throw ScenarioError(Origin{file, 1, p.column}, axis.key, "a value between commas", "nothing");
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      if (axis.values[i] == p.text) {
        throw ScenarioError::with_message(Origin{file, 1, p.column}, axis.key,
                                          "value '" + p.text + "' appears twice in this grid (column " +
                                              std::to_string(axis.value_columns[i]) + ")");
      }
    }
    axis.values.push_back(std::move(p.text));
    axis.value_columns.push_back(p.column);
  }
  return axis;
}

// Letters, digits and . - + stay; anything else (spaces, slashes, brackets, quotes) becomes '_'.
std::string sanitise(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
    out.push_back(keep ? c : '_');
  }
  return out;
}

std::string dir_name(const SweepPlan& plan, const SweepPoint& p, std::size_t point_count) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(point_count - 1).size());
  std::string name = std::to_string(p.index);
  name.insert(0, width - name.size(), '0');
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    name += '_';
    name += sanitise(plan.axes[a].key);
    name += '=';
    name += sanitise(plan.value(p, a));
  }
  if (name.size() > kMaxDirNameLength) name.resize(kMaxDirNameLength);
  return name;
}

// load_scenario reports an error in the point's grid override at "--set[N]" (N counts the user's
// --set options first); move it to the --grid option and the value's column there. Each error of
// a combined one is moved on its own (a bad user --set reported first must not keep a grid key's
// error at a "--set[N]" the user never wrote: found by tests/fuzz/fuzz_overrides).
ScenarioError locate_in_grid(const ScenarioError& e, const SweepPlan& plan, const SweepPoint& p) {
  if (!e.errors().empty()) {
    std::vector<ScenarioError> moved;
    moved.reserve(e.errors().size());
    for (const ScenarioError& part : e.errors()) moved.push_back(locate_in_grid(part, plan, p));
    return ScenarioError::combined(moved);
  }
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    const std::string set_name = set_option_name(plan.user_overrides.size() + a + 1);
    if (e.origin().file != set_name) continue;
    const GridAxis& axis = plan.axes[a];
    // In "key=value" the value starts at column key + 2; in the --grid text, at its own column.
    const int override_value_column = static_cast<int>(axis.key.size()) + 2;
    int column = e.origin().column;
    if (column >= override_value_column) column += axis.value_columns[p.value_index[a]] - override_value_column;
    const std::string grid_name = grid_option_name(axis.option_index);
    std::string message = e.message();
    for (std::size_t at = message.find(set_name); at != std::string::npos; at = message.find(set_name, at + grid_name.size())) {
      message.replace(at, set_name.size(), grid_name);
    }
    return ScenarioError::with_message(Origin{grid_name, 1, column}, e.key_path(), message);
  }
  return e;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void flatten(const nlohmann::json& node, const std::string& path, std::map<std::string, std::string>& out) {
  if (node.is_object()) {
    for (const auto& [key, child] : node.items()) flatten(child, path.empty() ? key : path + "." + key, out);
  } else if (node.is_number() || node.is_boolean()) {
    out[path] = node.dump();
  }
}

}  // namespace

std::vector<GridAxis> parse_grid(const std::vector<std::string>& options) {
  std::vector<GridAxis> axes;
  for (std::size_t i = 0; i < options.size(); ++i) {
    GridAxis axis = parse_axis(options[i], static_cast<int>(i) + 1);
    for (const GridAxis& earlier : axes) {
      if (earlier.key == axis.key) {
        throw ScenarioError::with_message(Origin{grid_option_name(axis.option_index), 1, 1}, axis.key,
                                          "already swept by " + grid_option_name(earlier.option_index));
      }
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::string grid_override(const GridAxis& axis, std::size_t value_index) { return axis.key + "=" + axis.values[value_index]; }

SweepPlan expand_grid(const fs::path& scenario_file, const std::vector<std::string>& user_overrides,
                      const std::vector<std::string>& grid_options) {
  SweepPlan plan;
  plan.scenario_file = scenario_file;
  plan.user_overrides = user_overrides;
  plan.axes = parse_grid(grid_options);
  if (plan.axes.empty()) {
    throw ScenarioError::with_message(Origin{"--grid", 0, 0}, "", "a sweep needs at least one --grid key.path=v1,v2,...");
  }
  std::size_t count = 1;
  for (const GridAxis& axis : plan.axes) {
    count *= axis.values.size();
    if (count > kMaxPoints) {
      throw ScenarioError(Origin{grid_option_name(axis.option_index), 1, 1}, axis.key,
                          "a grid of at most " + std::to_string(kMaxPoints) + " points", "more");
    }
  }

  // Product order, the first axis slowest: point i's value on the last axis is i mod its size.
  for (std::size_t i = 0; i < count; ++i) {
    SweepPoint p;
    p.index = i;
    p.value_index.resize(plan.axes.size());
    std::size_t rest = i;
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      p.value_index[a] = rest % plan.axes[a].values.size();
      rest /= plan.axes[a].values.size();
    }
    p.set_overrides = user_overrides;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) p.set_overrides.push_back(grid_override(plan.axes[a], p.value_index[a]));
    p.dir_name = dir_name(plan, p, count);
    plan.points.push_back(std::move(p));
  }
  return plan;
}


SweepPlan plan_sweep(const fs::path& scenario_file, const std::vector<std::string>& user_overrides,
                     const std::vector<std::string>& grid_options) {
  SweepPlan plan = expand_grid(scenario_file, user_overrides, grid_options);
  load_points(plan);
  return plan;
}

void load_points(SweepPlan& plan, std::optional<PointRange> selected) {
  const PointRange range = selected.value_or(PointRange{0, plan.points.size() - 1});
  for (std::size_t i = range.first; i <= range.last && i < plan.points.size(); ++i) {
    SweepPoint& p = plan.points[i];
    try {
      p.resolved_yaml = scenario::resolved_yaml(scenario::load_scenario(plan.scenario_file, p.set_overrides));
    } catch (const ScenarioError& e) {
      throw locate_in_grid(e, plan, p);
    }
  }
}

fs::path point_dir(const fs::path& sweep_dir, const SweepPoint& point) { return sweep_dir / "points" / point.dir_name; }
fs::path point_log(const fs::path& sweep_dir, const SweepPoint& point) { return sweep_dir / "logs" / (point.dir_name + ".log"); }

PointState point_state(const fs::path& sweep_dir, const SweepPoint& point) {
  const fs::path dir = point_dir(sweep_dir, point);
  std::error_code ec;
  // metrics.json is the last file a run writes, and the directory only gets its name when the
  // run has committed; still, check both so that a directory put there by hand does not count.
  if (!fs::is_regular_file(dir / "metrics.json", ec) || !fs::is_regular_file(dir / "scenario.resolved.yaml", ec)) {
    return PointState::kMissing;
  }
  return read_file(dir / "scenario.resolved.yaml") == point.resolved_yaml ? PointState::kComplete : PointState::kStale;
}

std::vector<std::pair<std::string, std::string>> select_metrics(const nlohmann::json& metrics, const std::vector<std::string>& prefixes) {
  std::map<std::string, std::string> selected;  // sorted, and overlapping prefixes count once
  for (const std::string& prefix : prefixes) {
    const nlohmann::json* node = &metrics;
    std::istringstream segments(prefix);
    for (std::string key; node != nullptr && std::getline(segments, key, '.');) {
      const auto it = node->is_object() ? node->find(key) : node->end();
      node = it == node->end() ? nullptr : &*it;
    }
    if (node != nullptr) flatten(*node, prefix, selected);
  }
  return {selected.begin(), selected.end()};
}

SweepTable sweep_table(const SweepPlan& plan, const fs::path& sweep_dir, const std::vector<PointOutcome>& outcomes,
                       const std::vector<std::string>& metric_prefixes) {
  SweepTable table;
  table.outcomes = outcomes;
  std::vector<std::map<std::string, std::string>> values(plan.points.size());
  std::set<std::string> columns;
  // A metric named like a grid key ("seed") would repeat that column's name; the grid column stays.
  std::set<std::string> grid_keys;
  for (const GridAxis& axis : plan.axes) grid_keys.insert(axis.key);
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    if (!table.outcomes[i].ok) continue;
    const fs::path file = point_dir(sweep_dir, plan.points[i]) / "metrics.json";
    try {
      for (auto& [key, value] : select_metrics(nlohmann::json::parse(read_file(file)), metric_prefixes)) {
        if (grid_keys.count(key) != 0) continue;
        columns.insert(key);
        values[i].emplace(key, std::move(value));
      }
    } catch (const nlohmann::json::exception& e) {
      table.outcomes[i] = PointOutcome{false, "cannot read " + file.string() + ": " + e.what()};
      values[i].clear();
    }
  }

  for (const GridAxis& axis : plan.axes) table.header.push_back(axis.key);
  table.first_metric_column = table.header.size();
  table.metric_columns = columns.size();
  table.header.insert(table.header.end(), columns.begin(), columns.end());
  table.header.emplace_back("status");
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    std::vector<std::string> row;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) row.push_back(plan.value(plan.points[i], a));
    for (const std::string& column : columns) {
      const auto it = values[i].find(column);
      row.push_back(it == values[i].end() ? std::string() : it->second);
    }
    row.push_back(table.outcomes[i].ok ? std::string("ok") : "failed: " + table.outcomes[i].failure);
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string to_csv(const SweepTable& table) {
  std::string out;
  auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) out.push_back(',');
      out += csv_field(cells[c]);
    }
    out.push_back('\n');
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  return out;
}

namespace {

// A location in `text` of byte `offset`, 1-based line and column (for a JSON error).
Origin origin_of_byte(const fs::path& file, const std::string& text, std::size_t offset) {
  Origin o{file.string(), 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++o.line;
      o.column = 1;
    } else {
      ++o.column;
    }
  }
  return o;
}

// sweep_json's layout, the points' statuses and the summary given.
nlohmann::ordered_json sweep_json_layout(const SweepPlan& plan, const std::vector<std::string>& metric_prefixes,
                                         const std::function<std::string(std::size_t)>& status) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["scenario"] = plan.scenario_file.string();
  j["set"] = plan.user_overrides;
  ordered_json grid = ordered_json::array();
  for (const GridAxis& axis : plan.axes) grid.push_back({{"key", axis.key}, {"values", axis.values}});
  j["grid"] = std::move(grid);
  j["metrics"] = metric_prefixes;
  ordered_json points = ordered_json::array();
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const SweepPoint& p = plan.points[i];
    ordered_json values = ordered_json::object();
    for (std::size_t a = 0; a < plan.axes.size(); ++a) values[plan.axes[a].key] = plan.value(p, a);
    points.push_back({{"index", p.index}, {"dir", (fs::path("points") / p.dir_name).string()}, {"values", std::move(values)}, {"status", status(i)}});
  }
  j["points"] = std::move(points);
  return j;
}

}  // namespace

std::string sweep_json(const SweepPlan& plan, const SweepTable& table, const std::vector<std::string>& metric_prefixes) {
  nlohmann::ordered_json j = sweep_json_layout(plan, metric_prefixes, [&](std::size_t i) {
    const PointOutcome& outcome = table.outcomes[i];
    return outcome.ok ? std::string("ok") : "failed: " + outcome.failure;
  });
  const auto failed = static_cast<std::size_t>(std::count_if(table.outcomes.begin(), table.outcomes.end(), [](const PointOutcome& o) { return !o.ok; }));
  j["summary"] = {{"points", plan.points.size()}, {"ok", plan.points.size() - failed}, {"failed", failed}};
  return j.dump(2) + "\n";
}

void write_file_atomically(const fs::path& path, std::string_view contents) {
  fs::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string() + ": " + ec.message());
}


std::string planned_sweep_json(const SweepPlan& plan, const std::vector<std::string>& metric_prefixes, const fs::path& working_directory) {
  nlohmann::ordered_json j = sweep_json_layout(plan, metric_prefixes, [](std::size_t) { return std::string("planned"); });
  j["summary"] = {{"points", plan.points.size()}, {"planned", plan.points.size()}};
  j["working_directory"] = working_directory.string();
  return j.dump(2) + "\n";
}

SweepRequest read_sweep_request(const fs::path& file) {
  const std::string text = read_file(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ScenarioError::with_message(origin_of_byte(file, text, e.byte > 0 ? e.byte - 1 : 0), "",
                                      std::string("not the JSON of a sweep plan (") + e.what() + ")");
  }
  auto fail = [&](const std::string& key, const std::string& expected) {
    return ScenarioError(Origin{file.string(), 1, 1}, key, expected, "something else or nothing (is this a bcisim sweep.json?)");
  };
  auto strings = [&](const nlohmann::json& node, const std::string& key) {
    std::vector<std::string> out;
    if (!node.is_array()) throw fail(key, "a list of strings");
    for (const auto& item : node) {
      if (!item.is_string()) throw fail(key, "a list of strings");
      out.push_back(item.get<std::string>());
    }
    return out;
  };
  if (!j.is_object()) throw fail("", "a JSON object");
  SweepRequest r;
  if (!j.contains("scenario") || !j["scenario"].is_string()) throw fail("scenario", "the scenario file (a string)");
  r.scenario_file = j["scenario"].get<std::string>();
  r.user_overrides = strings(j.contains("set") ? j["set"] : nlohmann::json(), "set");
  r.metrics = strings(j.contains("metrics") ? j["metrics"] : nlohmann::json(), "metrics");
  if (!j.contains("grid") || !j["grid"].is_array() || j["grid"].empty()) throw fail("grid", "a list of {key, values}");
  for (std::size_t a = 0; a < j["grid"].size(); ++a) {
    const nlohmann::json& axis = j["grid"][a];
    const std::string where = "grid[" + std::to_string(a) + "]";
    if (!axis.is_object() || !axis.contains("key") || !axis["key"].is_string()) throw fail(where + ".key", "a key path (a string)");
    const std::vector<std::string> values = strings(axis.contains("values") ? axis["values"] : nlohmann::json(), where + ".values");
    // The values were split on commas outside brackets and quotes, so joined with commas they
    // split back into the same values.
    std::string option = axis["key"].get<std::string>() + "=";
    for (std::size_t v = 0; v < values.size(); ++v) {
      if (v > 0) option += ',';
      option += values[v];
    }
    r.grid_options.push_back(std::move(option));
  }
  if (j.contains("working_directory")) {
    if (!j["working_directory"].is_string()) throw fail("working_directory", "a folder (a string)");
    r.working_directory = j["working_directory"].get<std::string>();
  }
  return r;
}

fs::path scenario_to_load(const SweepRequest& request) {
  if (request.scenario_file.is_absolute() || request.working_directory.empty()) return request.scenario_file;
  return request.working_directory / request.scenario_file;
}

std::vector<std::string> point_run_arguments(const fs::path& scenario_file, const SweepPoint& point, const fs::path& sweep_dir) {
  // The points run side by side (-j, or one per task of an array job); each child on one thread.
  std::vector<std::string> args{"run", scenario_file.string(), "--jobs", "1"};
  for (const std::string& s : point.set_overrides) {
    args.emplace_back("--set");
    args.push_back(s);
  }
  args.emplace_back("--out");
  args.push_back(point_dir(sweep_dir, point).string());
  args.emplace_back("--force");  // DIR/points/ is the sweep's own: a point recomputed replaces whatever its folder holds
  return args;
}

std::string shell_quoted(std::string_view word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || std::string_view("_./=:,+%@-").find(c) != std::string_view::npos;
  });
  if (plain) return std::string(word);
  std::string quoted = "'";
  for (const char c : word) {
    if (c == '\'') quoted += "'\\''";  // close the quotes, an escaped quote, reopen
    else quoted += c;
  }
  quoted += '\'';
  return quoted;
}

std::string points_txt(const SweepPlan& plan, const fs::path& executable, const fs::path& scenario_file, const fs::path& sweep_dir) {
  std::string text;
  for (const SweepPoint& p : plan.points) {
    std::string command = shell_quoted(executable.string());
    for (const std::string& word : point_run_arguments(scenario_file, p, sweep_dir)) {
      command += ' ';
      command += shell_quoted(word);
    }
    text += std::to_string(p.index);
    text += '\t';
    text += command;
    text += '\n';
  }
  return text;
}

fs::path point_failure_file(const fs::path& sweep_dir, const SweepPoint& point) { return sweep_dir / "logs" / (point.dir_name + ".failed"); }

}  // namespace bcisim::run
