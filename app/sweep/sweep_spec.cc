#include "app/sweep/sweep_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/format.h"
#include "common/limits.h"
#include "common/params.h"
#include "common/text_file.h"
#include "common/yaml_params.h"

namespace mixsim::sweep {
namespace {

namespace fs = std::filesystem;

struct Ctx {
  YamlSource src;
};

// A scalar as `--set` needs it: plain when YAML reads it back as the same scalar,
// double-quoted otherwise.
std::string OverrideValue(const std::string& v) {
  if (v.empty()) return "\"\"";
  const bool plain = v.find_first_of(":#{}[],&*!|>'\"%@`=") == std::string::npos && v.front() != ' ' &&
                     v.back() != ' ' && v.front() != '-';
  if (plain) return v;
  char* end = nullptr;
  std::strtod(v.c_str(), &end);
  return end && *end == '\0' ? v : QuoteYaml(v);
}

// Every key of a `set:` map as key=value; the values must be scalars.
std::vector<std::string> ReadSets(const YAML::Node& node, const std::string& path, const Ctx& ctx) {
  const Params p = MapToParams(node, path, ctx.src);
  std::vector<std::string> sets;
  for (const ParamEntry& e : p.entries) {
    if (e.kind != ParamKind::kScalar) {
      throw ConfigError(e.mark, path + "." + e.key, "expected a scalar value to set, got a list or map");
    }
    if (e.key.empty() || e.key.find_first_of(" =") != std::string::npos) {
      throw ConfigError(e.key_mark, path + "." + e.key, "expected a world key path (a.b.c), got '" + e.key + "'");
    }
    sets.push_back(e.key + "=" + OverrideValue(e.values[0]));
  }
  return sets;
}

std::vector<std::string> RangeValues(const YAML::Node& node, const std::string& path, const Ctx& ctx) {
  const Params p = MapToParams(node, path, ctx.src);
  ParamReader r(p);
  r.Require("from", "the first value");
  r.Require("to", "the last value");
  const double from = r.Double("from", 0.0);
  const double to = r.Double("to", 0.0);
  if (r.Has("step") == r.Has("count")) r.Fail("step", "expected exactly one of step or count");
  std::vector<double> v;
  if (r.Has("count")) {
    const std::int64_t n = r.Int("count", 2, 1, limits::kMaxSweepRuns);
    if (n == 1 && from != to) r.Fail("count", "expected count >= 2 when from != to, got 1");
    for (std::int64_t i = 0; i < n; ++i) {
      v.push_back(n == 1 ? from : i == n - 1 ? to : from + (to - from) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
  } else {
    const double step = r.Double("step", 1.0);
    if (!(step != 0.0) || (to - from) * step < 0.0) {
      r.Fail("step", "expected a step that leads from " + FormatShortest(from) + " to " + FormatShortest(to) +
                         ", got " + FormatShortest(step));
    }
    const double n = std::floor((to - from) / step + 1e-9) + 1.0;
    if (n > static_cast<double>(limits::kMaxSweepRuns)) {
      r.Fail("step", "expected at most " + std::to_string(limits::kMaxSweepRuns) + " values, got " + FormatShortest(n));
    }
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
      // Rounded to 12 significant digits so 0.1 steps read 0.3, not 0.30000000000000004.
      const double x = from + step * static_cast<double>(i);
      v.push_back(std::stod(FormatFixed(x, 12)));
    }
  }
  r.Finish();
  std::vector<std::string> out;
  for (double x : v) out.push_back(FormatShortest(x));
  return out;
}

Axis ReadAxis(const YAML::Node& node, const std::string& path, const Ctx& ctx) {
  const Params p = MapToParams(node, path, ctx.src);
  ParamReader r(p);
  Axis a;
  a.mark = MarkOf(node, path, ctx.src);
  r.Require("key", "the world key path the axis sets");
  a.key = r.String("key", "");
  if (a.key.empty() || a.key.find_first_of(" =") != std::string::npos) {
    r.Fail("key", "expected a world key path (a.b.c), got '" + a.key + "'");
  }
  if (a.key == "seed") r.Fail("key", "expected a key other than seed (the sweep's seeds: set it), got 'seed'");
  if (a.key == "controller.name") {
    r.Fail("key", "expected a key other than controller.name (list the controllers under controllers:), got "
                  "'controller.name'");
  }
  if (r.Has("values") == r.Has("range")) r.Fail("values", "expected exactly one of values or range");
  if (r.Has("values")) {
    r.Use("values");
    const ParamEntry* e = nullptr;
    for (const ParamEntry& x : p.entries) {
      if (x.key == "values") e = &x;
    }
    if (e->kind != ParamKind::kList || e->values.empty()) {
      throw ConfigError(e->mark, path + ".values", "expected a non-empty list of scalars");
    }
    for (const std::string& v : e->values) a.values.push_back(OverrideValue(v));
  } else {
    r.Use("range");
    a.values = RangeValues(node["range"], path + ".range", ctx);
  }
  r.Finish();
  return a;
}

std::vector<AxisGroup> ReadAxes(const YAML::Node& node, const std::string& path, const Ctx& ctx) {
  if (!node.IsSequence() || node.size() == 0) {
    throw ConfigError(MarkOf(node, path, ctx.src), path, "expected a non-empty list of axes");
  }
  std::vector<AxisGroup> groups;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string ipath = path + "[" + std::to_string(i) + "]";
    if (node[i].IsMap() && node[i]["zip"].IsDefined()) {
      const Params p = MapToParams(node[i], ipath, ctx.src);
      ParamReader r(p);
      r.Use("zip");
      r.Finish();
      const YAML::Node list = node[i]["zip"];
      const std::string zpath = ipath + ".zip";
      if (!list.IsSequence() || list.size() < 2) {
        throw ConfigError(MarkOf(list, zpath, ctx.src), zpath, "expected a list of at least two axes to zip");
      }
      AxisGroup g;
      g.zipped = true;
      for (size_t j = 0; j < list.size(); ++j) {
        g.axes.push_back(ReadAxis(list[j], zpath + "[" + std::to_string(j) + "]", ctx));
        if (g.axes.back().values.size() != g.axes.front().values.size()) {
          throw ConfigError(g.axes.back().mark, zpath + "[" + std::to_string(j) + "]",
                            "expected as many values as the first zipped axis (" +
                                std::to_string(g.axes.front().values.size()) + "), got " +
                                std::to_string(g.axes.back().values.size()));
        }
      }
      groups.push_back(g);
    } else {
      groups.push_back(AxisGroup{{ReadAxis(node[i], ipath, ctx)}, false});
    }
  }
  return groups;
}

ControllerVariant ReadController(const YAML::Node& node, const std::string& path, const Ctx& ctx) {
  ControllerVariant c;
  if (node.IsScalar()) {
    c.name = c.label = node.Scalar();
  } else {
    const Params p = MapToParams(node, path, ctx.src);
    ParamReader r(p);
    r.Require("name", "a controller plugin's name");
    c.name = r.String("name", "");
    c.label = r.String("label", c.name);
    if (r.Has("set")) {
      r.Use("set");
      c.sets = ReadSets(node["set"], path + ".set", ctx);
    }
    if (r.Has("axes")) {
      r.Use("axes");
      c.groups = ReadAxes(node["axes"], path + ".axes", ctx);
    }
    r.Finish();
  }
  const auto ok = [](const std::string& s) {
    if (s.empty()) return false;
    for (char ch : s) {
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.' && ch != '=') return false;
    }
    return true;
  };
  if (!ok(c.name) || !ok(c.label)) {
    throw ConfigError(MarkOf(node, path, ctx.src), path,
                      "expected a controller name and label of letters, digits, '_', '-', '.' and '=', got '" +
                          (ok(c.name) ? c.label : c.name) + "'");
  }
  return c;
}

std::vector<std::uint64_t> ReadSeeds(const YAML::Node& node, const Ctx& ctx) {
  std::vector<std::uint64_t> seeds;
  if (node.IsSequence()) {
    if (node.size() == 0) throw ConfigError(MarkOf(node, "seeds", ctx.src), "seeds", "expected a non-empty list of seeds");
    std::set<std::uint64_t> seen;
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string ipath = "seeds[" + std::to_string(i) + "]";
      const std::string text = node[i].IsScalar() ? node[i].Scalar() : "";
      char* end = nullptr;
      const long long v = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || v < 0 || text.find_first_not_of("0123456789") != std::string::npos) {
        throw ConfigError(MarkOf(node[i], ipath, ctx.src), ipath,
                          "expected a non-negative integer seed, got '" + text + "'");
      }
      if (!seen.insert(static_cast<std::uint64_t>(v)).second) {
        throw ConfigError(MarkOf(node[i], ipath, ctx.src), ipath, "expected distinct seeds, got " + text + " twice");
      }
      seeds.push_back(static_cast<std::uint64_t>(v));
    }
    return seeds;
  }
  const Params p = MapToParams(node, "seeds", ctx.src);
  ParamReader r(p);
  r.Require("count", "the number of seeds");
  const std::int64_t count = r.Int("count", 1, 1, limits::kMaxSweepRuns);
  const std::int64_t first = r.Int("first", 1, 0, std::int64_t{1} << 52);
  r.Finish();
  for (std::int64_t i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(first + i));
  return seeds;
}

// The items of the list at `key`, each a scalar: `what_list` when the node is not a list
// (or is empty where `non_empty`), `what_item` for an item that is not a scalar.
struct ListItem {
  std::string text;
  std::string path;  // key[i]
  YAML::Node node;
};
std::vector<ListItem> ReadScalarList(const YAML::Node& list, const std::string& key, bool non_empty,
                                     const std::string& what_list, const std::string& what_item, const Ctx& ctx) {
  if (!list.IsSequence() || (non_empty && list.size() == 0)) throw ConfigError(MarkOf(list, key, ctx.src), key, what_list);
  std::vector<ListItem> items;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string ipath = key + "[" + std::to_string(i) + "]";
    if (!list[i].IsScalar()) throw ConfigError(MarkOf(list[i], ipath, ctx.src), ipath, what_item);
    items.push_back({list[i].Scalar(), ipath, list[i]});
  }
  return items;
}

SweepSpec Build(const YAML::Node& root, const Ctx& ctx) {
  SweepSpec s;
  const Params p = MapToParams(root, "", ctx.src);
  ParamReader r(p);
  s.name = r.String("name", fs::path(ctx.src.file).stem().string());
  s.description = r.String("description", "");
  if (r.Has("world") == r.Has("worlds")) r.Fail("world", "expected exactly one of world (a path) or worlds (a list)");
  const auto world_path = [&](const std::string& key, const std::string& rel, const YAML::Node& at) {
    const fs::path full = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(ctx.src.base_dir) / rel;
    const std::string path = full.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      throw ConfigError(MarkOf(at, key, ctx.src), key, "expected a world file, got '" + rel + "' (" + path +
                                                           (fs::exists(path, ec) ? " is not a file)" : " does not exist)"));
    }
    return path;
  };
  if (r.Has("world")) {
    s.worlds.push_back(world_path("world", r.String("world", ""), root["world"]));
  } else {
    r.Use("worlds");
    for (const ListItem& w : ReadScalarList(root["worlds"], "worlds", true, "expected a non-empty list of world files",
                                            "expected a world file path", ctx)) {
      s.worlds.push_back(world_path(w.path, w.text, w.node));
    }
  }
  if (r.Has("set")) {
    r.Use("set");
    s.sets = ReadSets(root["set"], "set", ctx);
    for (const std::string& o : s.sets) {
      if (o.rfind("seed=", 0) == 0) r.Fail("set", "expected no seed here (the sweep's seeds: set it), got '" + o + "'");
      if (o.rfind("controller.name=", 0) == 0) {
        r.Fail("set", "expected no controller.name here (list the controllers under controllers:), got '" + o + "'");
      }
    }
  }
  if (r.Has("axes")) {
    r.Use("axes");
    s.groups = ReadAxes(root["axes"], "axes", ctx);
  }
  r.Require("seeds", "{count: N} or a list of seeds");
  r.Use("seeds");
  s.seeds = ReadSeeds(root["seeds"], ctx);
  if (r.Has("controllers")) {
    r.Use("controllers");
    const YAML::Node list = root["controllers"];
    if (!list.IsSequence() || list.size() == 0) {
      throw ConfigError(MarkOf(list, "controllers", ctx.src), "controllers", "expected a non-empty list of controllers");
    }
    std::set<std::string> labels;
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string ipath = "controllers[" + std::to_string(i) + "]";
      s.controllers.push_back(ReadController(list[i], ipath, ctx));
      if (!labels.insert(s.controllers.back().label).second) {
        throw ConfigError(MarkOf(list[i], ipath, ctx.src), ipath,
                          "expected distinct labels (add label: to tell two variants apart), got '" +
                              s.controllers.back().label + "' twice");
      }
    }
  } else {
    s.controllers.push_back(ControllerVariant{"world", "", {}, {}});
  }
  if (r.Has("plugin_dirs")) {
    r.Use("plugin_dirs");
    for (const ListItem& d : ReadScalarList(root["plugin_dirs"], "plugin_dirs", false, "expected a list of directories",
                                            "expected a directory", ctx)) {
      const fs::path full = fs::path(d.text).is_absolute() ? fs::path(d.text) : fs::path(ctx.src.base_dir) / d.text;
      std::error_code ec;
      if (d.text.empty() || !fs::is_directory(full, ec)) {
        throw ConfigError(MarkOf(d.node, d.path, ctx.src), d.path, "expected a directory, got '" + d.text + "'");
      }
      s.plugin_dirs.push_back(fs::absolute(full).lexically_normal().string());
    }
  }
  if (r.Has("metrics")) {
    r.Use("metrics");
    for (const ListItem& m : ReadScalarList(root["metrics"], "metrics", true,
                                            "expected a non-empty list of metrics.json entries", "expected a metric name",
                                            ctx)) {
      s.metrics.push_back(m.text);
      s.metric_marks.push_back(MarkOf(m.node, m.path, ctx.src));
    }
  } else {
    s.metrics = DefaultSweepMetrics();
    s.metric_marks.assign(s.metrics.size(), SourceMark{});
  }
  r.Finish();
  // Every key set once per run: an axis may not repeat another axis or a fixed set.
  std::set<std::string> keys;
  for (const std::string& o : s.sets) keys.insert(o.substr(0, o.find('=')));
  for (const AxisGroup& g : s.groups) {
    for (const Axis& a : g.axes) {
      if (!keys.insert(a.key).second) {
        throw ConfigError(a.mark, "axes", "expected each key once among set and axes, got '" + a.key + "' twice");
      }
    }
  }
  for (const ControllerVariant& c : s.controllers) {
    std::set<std::string> mine = keys;
    for (const std::string& o : c.sets) mine.insert(o.substr(0, o.find('=')));
    for (const AxisGroup& g : c.groups) {
      for (const Axis& a : g.axes) {
        if (!mine.insert(a.key).second) {
          throw ConfigError(a.mark, "controllers", "expected each key once among set and axes, got '" + a.key + "' twice");
        }
      }
    }
  }
  std::int64_t total = 0;
  for (const ControllerVariant& c : s.controllers) {
    double n = static_cast<double>(s.worlds.size()) * static_cast<double>(s.seeds.size());
    for (const std::vector<AxisGroup>* groups : {static_cast<const std::vector<AxisGroup>*>(&s.groups), &c.groups}) {
      for (const AxisGroup& g : *groups) n *= static_cast<double>(g.axes.front().values.size());
    }
    total += n > 1e15 ? std::int64_t{1} << 50 : static_cast<std::int64_t>(n);
  }
  if (total > limits::kMaxSweepRuns) {
    throw ConfigError(SourceMark{ctx.src.file, 1, 1}, "",
                      "expected at most " + std::to_string(limits::kMaxSweepRuns) +
                          " runs (worlds × controllers × axis values × seeds), got " + std::to_string(total));
  }
  return s;
}

// The crossed combinations of `groups`: for each, the (key, value) pairs.
std::vector<std::vector<std::pair<std::string, std::string>>> Combinations(const std::vector<AxisGroup>& groups) {
  std::vector<std::vector<std::pair<std::string, std::string>>> out{{}};
  for (const AxisGroup& g : groups) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& prefix : out) {
      for (size_t i = 0; i < g.axes.front().values.size(); ++i) {
        auto c = prefix;
        for (const Axis& a : g.axes) c.emplace_back(a.key, a.values[i]);
        next.push_back(std::move(c));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& DefaultSweepMetrics() {
  static const std::vector<std::string> m = {"distance_m.av1",     "distance_m.hv",       "min_gap_av_hv_m",
                                             "min_gap_av_av_m",    "time_below_delta_s",  "slack_integral_m_s",
                                             "collisions",         "solver_failures",     "controller_time_s.mean"};
  return m;
}

SweepSpec ParseSweep(const std::string& text, const std::string& display_name, const std::string& base_dir) {
  Ctx ctx;
  ctx.src.file = display_name;
  ctx.src.base_dir = base_dir;
  const YAML::Node root = ParseYamlDocument(text, display_name, "a sweep");
  try {
    SweepSpec s = Build(root, ctx);
    s.source_file = display_name;
    s.source_text = text;
    return s;
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceMark{display_name, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
}

SweepSpec LoadSweep(const std::string& path) {
  const std::string text = ReadTextFile(path, "cannot read the sweep file; expected a readable YAML file");
  return ParseSweep(text, path, fs::path(path).parent_path().string());
}

std::vector<std::string> PlanAxes(const SweepSpec& s) {
  std::vector<std::string> keys;
  if (s.worlds.size() > 1) keys.push_back("world");
  const auto add = [&](const std::vector<AxisGroup>& groups) {
    for (const AxisGroup& g : groups) {
      for (const Axis& a : g.axes) {
        if (std::find(keys.begin(), keys.end(), a.key) == keys.end()) keys.push_back(a.key);
      }
    }
  };
  add(s.groups);
  for (const ControllerVariant& c : s.controllers) add(c.groups);
  return keys;
}

std::vector<PlannedRun> ExpandSweep(const SweepSpec& s) {
  const std::vector<std::string> axes = PlanAxes(s);
  size_t global_pairs = 0;  // the (key, value) pairs of a combination from the sweep's own axes
  for (const AxisGroup& g : s.groups) global_pairs += g.axes.size();
  std::vector<PlannedRun> runs;
  for (const std::string& world : s.worlds) {
    for (const ControllerVariant& c : s.controllers) {
      std::vector<AxisGroup> groups = s.groups;
      groups.insert(groups.end(), c.groups.begin(), c.groups.end());
      for (const auto& combo : Combinations(groups)) {
        for (std::uint64_t seed : s.seeds) {
          PlannedRun r;
          r.index = static_cast<int>(runs.size());
          r.world = world;
          r.label = c.label;
          r.controller = c.name;
          r.axis_values.assign(axes.size(), "");
          if (s.worlds.size() > 1) r.axis_values[0] = fs::path(world).stem().string();
          // The sweep's sets, its axes, then the variant's sets and axes.
          r.overrides = s.sets;
          for (size_t i = 0; i < combo.size(); ++i) {
            if (i == global_pairs) r.overrides.insert(r.overrides.end(), c.sets.begin(), c.sets.end());
            const auto& [key, value] = combo[i];
            r.axis_values[std::find(axes.begin(), axes.end(), key) - axes.begin()] = value;
            r.overrides.push_back(key + "=" + value);
          }
          if (combo.size() <= global_pairs) r.overrides.insert(r.overrides.end(), c.sets.begin(), c.sets.end());
          r.seed = seed;
          r.overrides.push_back("seed=" + std::to_string(seed));
          runs.push_back(std::move(r));
        }
      }
    }
  }
  return runs;
}

}  // namespace mixsim::sweep
