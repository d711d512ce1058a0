// A sweep file (docs/sweeps.md): one or more worlds, fixed `--set` overrides, axes of
// overrides (crossed, or zipped within a `zip` group), seeds, the controllers to
// compare (each with overrides and axes of its own) and the metrics to aggregate. Read
// as strictly as a world: unknown keys, wrong types and bad values are located errors.
// ExpandSweep turns it into the runs of a plan, in a fixed order.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/error.h"

namespace mixsim::sweep {

// One override key and the values it takes (YAML scalars, as text for `--set`).
struct Axis {
  std::string key;  // a world key path, e.g. controller.params.horizon_steps
  std::vector<std::string> values;
  SourceMark mark;
};
// Crossed with every other group; the axes inside a zipped group advance together.
struct AxisGroup {
  std::vector<Axis> axes;
  bool zipped = false;
};

struct ControllerVariant {
  std::string label;  // how tables name it (default: the name)
  std::string name;   // a controller plugin; empty: the world's own
  std::vector<std::string> sets;  // key=value, after the sweep's
  std::vector<AxisGroup> groups;  // crossed with the sweep's axes
};

struct SweepSpec {
  std::string source_file;  // as given
  std::string source_text;
  std::string name, description;
  std::vector<std::string> worlds;  // resolved against the sweep file's directory
  std::vector<std::string> sets;    // key=value
  std::vector<AxisGroup> groups;
  std::vector<std::uint64_t> seeds;
  std::vector<ControllerVariant> controllers;  // never empty (the world's own: name "")
  std::vector<std::string> metrics;            // metrics.json entries ("distance_m.av1")
  std::vector<SourceMark> metric_marks;        // where each is named (unknown for the defaults)
  std::vector<std::string> plugin_dirs;        // searched first for controller plugins
};

// The metrics summarised when the file names none.
const std::vector<std::string>& DefaultSweepMetrics();

// Throws ConfigError "file:line:col: key: what; expected ..., got ..." for bad input.
SweepSpec ParseSweep(const std::string& text, const std::string& display_name, const std::string& base_dir);
SweepSpec LoadSweep(const std::string& path);

// One run of a sweep.
struct PlannedRun {
  int index = 0;
  std::string world;       // path
  std::string label;       // the controller variant's label
  std::string controller;  // plugin name; empty: the world's own
  // The value of every axis of the sweep, in PlanAxes order ("" where the run's
  // variant lacks that axis); "world" first when the sweep has several worlds.
  std::vector<std::string> axis_values;
  std::vector<std::string> overrides;  // every --set, the seed last
  std::uint64_t seed = 0;
};

// The axis keys of the plan: "world" (with several worlds), the sweep's axes, then
// every controller's axes not already listed.
std::vector<std::string> PlanAxes(const SweepSpec& s);
// Worlds, then controllers, then the crossed axes (the first slowest), then seeds.
// Throws ConfigError past limits::kMaxSweepRuns.
std::vector<PlannedRun> ExpandSweep(const SweepSpec& s);

}  // namespace mixsim::sweep
