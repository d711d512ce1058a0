#include "models/hitl_data.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/csv.h"
#include "common/error.h"
#include "common/format.h"

namespace mixsim {
namespace {

struct Column {
  const char* name;
  double HitlRow::*field;
};
constexpr std::array<Column, 11> kColumns = {{
    {"t_s", &HitlRow::t_s},
    {"av1_v_mps", &HitlRow::av1_v_mps},
    {"av1_a_mps2", &HitlRow::av1_a_mps2},
    {"av1_p_m", &HitlRow::av1_p_m},
    {"av2_v_mps", &HitlRow::av2_v_mps},
    {"av2_a_mps2", &HitlRow::av2_a_mps2},
    {"av2_p_m", &HitlRow::av2_p_m},
    {"hv_v_mps", &HitlRow::hv_v_mps},
    {"hv_a_mps2", &HitlRow::hv_a_mps2},
    {"hv_p_m", &HitlRow::hv_p_m},
    {"hv_pedal", &HitlRow::hv_pedal},
}};

std::string BaseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// One count per kind of defect and column, so a bad file yields a few lines, not thousands.
struct DefectTally {
  std::string what;  // e.g. "hv_v_mps negative"
  int count = 0, kept = 0;
  int first_line = 0;
  double first_t = 0.0, first_value = 0.0;
  void Add(int line, double t, double value, bool is_kept) {
    if (count == 0) {
      first_line = line;
      first_t = t;
      first_value = value;
    }
    ++count;
    if (is_kept) ++kept;
  }
};

std::optional<HitlCollision> FindCollision(const std::vector<HitlRow>& rows,
                                           const HitlLoadOptions& o) {
  const int w = std::max(1, o.collision_window_samples);
  for (int k = 1; k < static_cast<int>(rows.size()); ++k) {
    double drop = 0.0, gap = rows[k].av2_p_m - rows[k].hv_p_m;
    for (int j = 1; j <= w && k - j >= 0; ++j) {
      drop = std::max(drop, rows[k - j].hv_v_mps - rows[k].hv_v_mps);
      gap = std::min(gap, rows[k - j].av2_p_m - rows[k - j].hv_p_m);
    }
    if (gap < o.collision_gap_m && drop >= o.collision_speed_drop_mps) {
      HitlCollision c;
      c.row = k;
      c.line = k + 2;  // header is line 1
      c.t_s = rows[k].t_s;
      c.gap_m = gap;
      c.hv_v_before_mps = rows[k - 1].hv_v_mps;
      c.hv_v_after_mps = rows[k].hv_v_mps;
      return c;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<double> HitlRun::LastAvSpeed() const {
  std::vector<double> u(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) u[i] = rows[i].av2_v_mps;
  return u;
}

std::vector<double> HitlRun::HvSpeed() const {
  std::vector<double> y(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) y[i] = rows[i].hv_v_mps;
  return y;
}

HitlRun LoadHitlRun(const std::string& path, const HitlLoadOptions& options) {
  return ParseHitlRun(CsvTable::Read(path), options);
}

HitlRun ParseHitlRun(std::string_view csv, const std::string& source,
                     const HitlLoadOptions& options) {
  return ParseHitlRun(CsvTable::Parse(std::string(csv), source), options);
}

HitlRun ParseHitlRun(const CsvTable& csv, const HitlLoadOptions& options) {
  HitlRun run;
  run.name = BaseName(csv.source());
  // Column index of each kColumns entry; other columns are reported and ignored.
  std::array<int, kColumns.size()> index;
  std::string header;
  for (const Column& k : kColumns) header.append(header.empty() ? "" : ",").append(k.name);
  for (std::size_t c = 0; c < kColumns.size(); ++c) index[c] = csv.Require(kColumns[c].name, header);
  for (std::size_t f = 0; f < csv.num_columns(); ++f) {
    const std::string& name = csv.header()[f];
    const bool known = std::any_of(kColumns.begin(), kColumns.end(),
                                   [&](const Column& c) { return name == c.name; });
    if (!known) {
      const SourceMark m = csv.Mark(CsvTable::kHeader, static_cast<int>(f));
      run.warnings.push_back(run.name + ":" + std::to_string(m.line) + ":" + std::to_string(m.col) +
                             ": unknown column '" + name + "' ignored");
    }
  }
  std::vector<HitlRow> rows(csv.num_rows());
  for (std::size_t r = 0; r < csv.num_rows(); ++r) {
    for (std::size_t c = 0; c < kColumns.size(); ++c) rows[r].*kColumns[c].field = csv.Number(r, index[c]);
  }
  if (rows.size() < 2) {
    throw ConfigError(SourceMark{csv.source(), rows.empty() ? 1 : csv.Line(rows.size() - 1), 1}, "",
                      "expected at least 2 data rows, got " + std::to_string(rows.size()));
  }
  run.rows_in_file = static_cast<int>(rows.size());

  run.collision = FindCollision(rows, options);
  const int keep = run.collision && options.cut_at_collision ? run.collision->row
                                                             : static_cast<int>(rows.size());

  if (run.collision) {
    const HitlCollision& c = *run.collision;
    std::string w = run.name + ": rear-end collision at t = " + FormatFixed(c.t_s, 2) + " s (gap " +
                    FormatFixed(c.gap_m, 2) + " m, HV speed " + FormatFixed(c.hv_v_before_mps, 2) +
                    " -> " + FormatFixed(c.hv_v_after_mps, 2) + " m/s); ";
    if (options.cut_at_collision) {
      w += "run cut there, " + std::to_string(keep) + " of " + std::to_string(run.rows_in_file) +
           " rows kept";
    } else {
      w += "whole run kept as asked; the last AV's logged speed is unreliable after it";
    }
    run.warnings.push_back(std::move(w));
  }
  // Defects, counted over the whole file; "kept" says how many lie in the rows used.
  DefectTally step{"time step outside [" + FormatShortest(options.min_step_s) + ", " +
                   FormatShortest(options.max_step_s) + "] s"};
  std::vector<DefectTally> accel, speed;
  const std::array<double HitlRow::*, 3> accel_fields = {&HitlRow::av1_a_mps2, &HitlRow::av2_a_mps2,
                                                         &HitlRow::hv_a_mps2};
  const std::array<double HitlRow::*, 3> speed_fields = {&HitlRow::av1_v_mps, &HitlRow::av2_v_mps,
                                                         &HitlRow::hv_v_mps};
  const std::array<const char*, 3> accel_names = {"av1_a_mps2", "av2_a_mps2", "hv_a_mps2"};
  const std::array<const char*, 3> speed_names = {"av1_v_mps", "av2_v_mps", "hv_v_mps"};
  for (int i = 0; i < 3; ++i) {
    accel.push_back({std::string(accel_names[i]) + " beyond +-" +
                     FormatShortest(options.max_abs_accel_mps2) + " m/s^2"});
    speed.push_back({std::string(speed_names[i]) + " negative"});
  }
  DefectTally pedal{"hv_pedal outside [0, 1]"};
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
    const HitlRow& r = rows[k];
    const int line = k + 2;
    const bool kept = k < keep;
    if (k > 0) {
      const double dt = r.t_s - rows[k - 1].t_s;
      if (dt < options.min_step_s || dt > options.max_step_s) step.Add(line, r.t_s, dt, kept);
    }
    for (int i = 0; i < 3; ++i) {
      if (std::abs(r.*accel_fields[i]) > options.max_abs_accel_mps2)
        accel[i].Add(line, r.t_s, r.*accel_fields[i], kept);
      if (r.*speed_fields[i] < 0.0) speed[i].Add(line, r.t_s, r.*speed_fields[i], kept);
    }
    if (r.hv_pedal < 0.0 || r.hv_pedal > 1.0) pedal.Add(line, r.t_s, r.hv_pedal, kept);
  }
  std::vector<const DefectTally*> all = {&step};
  for (int i = 0; i < 3; ++i) all.push_back(&speed[i]);
  for (int i = 0; i < 3; ++i) all.push_back(&accel[i]);
  all.push_back(&pedal);
  for (const DefectTally* d : all) {
    if (d->count == 0) continue;
    std::string w = run.name + ": " + d->what + " in " + std::to_string(d->count) +
                    (d->count == 1 ? " row" : " rows") + ", first at line " +
                    std::to_string(d->first_line) + " (t = " + FormatFixed(d->first_t, 2) +
                    " s: " + FormatFixed(d->first_value, 2) + ")";
    if (keep < run.rows_in_file) {
      w += d->kept == d->count ? ", all in the kept rows"
           : d->kept == 0      ? ", none in the kept rows"
                               : "; " + std::to_string(d->kept) + " of them in the kept rows";
    }
    run.warnings.push_back(std::move(w));
  }

  rows.resize(keep);
  run.cut = keep < run.rows_in_file;
  run.rows = std::move(rows);
  return run;
}

std::vector<double> ArxOpenLoop(const ArxCoefficients& arx, std::span<const double> u) {
  std::vector<double> out(u.size());
  History4 y_hist{}, u_hist{};  // zero history before the first row
  for (std::size_t k = 0; k < u.size(); ++k) {
    out[k] = ArxPredict(arx, y_hist, u_hist);  // (2): ARX_k from k-1..k-4
    PushHistory(&y_hist, out[k]);
    PushHistory(&u_hist, u[k]);
  }
  return out;
}

ResidualSet BuildResiduals(const ArxCoefficients& arx, const HitlRun& run,
                           const ResidualOptions& options) {
  if (options.first_sample < 1 || options.subsample < 1 || options.offset < 0) {
    throw std::invalid_argument(
        "hitl_data: residual options need first_sample >= 1, subsample >= 1, offset >= 0");
  }
  const std::vector<double> u = run.LastAvSpeed(), y = run.HvSpeed();
  const std::vector<double> arx_out = ArxOpenLoop(arx, u);
  std::vector<int> ks;
  for (int k = options.first_sample + options.offset; k < static_cast<int>(u.size());
       k += options.subsample) {
    ks.push_back(k);
  }
  ResidualSet s;
  s.inputs.resize(static_cast<Eigen::Index>(ks.size()), 2);
  s.targets.resize(static_cast<Eigen::Index>(ks.size()));
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const int k = ks[i];
    s.inputs(i, 0) = y[k - 1];
    s.inputs(i, 1) = u[k - 1];
    s.targets[i] = y[k] - arx_out[k];  // (4)
  }
  s.sample = std::move(ks);
  return s;
}

ResidualSet ConcatResiduals(const std::vector<ResidualSet>& sets) {
  Eigen::Index n = 0;
  for (const ResidualSet& s : sets) n += s.targets.size();
  ResidualSet out;
  out.inputs.resize(n, 2);
  out.targets.resize(n);
  Eigen::Index at = 0;
  for (const ResidualSet& s : sets) {
    out.inputs.middleRows(at, s.targets.size()) = s.inputs;
    out.targets.segment(at, s.targets.size()) = s.targets;
    out.sample.insert(out.sample.end(), s.sample.begin(), s.sample.end());
    at += s.targets.size();
  }
  return out;
}

}  // namespace mixsim
