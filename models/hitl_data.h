// The human-in-the-loop driving logs of data/hitl/ (data/README.md) and the paper's
// data protocol for the GP residual (Sec. II-C, eq. 4; Sec. IV-B):
//   u = av2_v_mps (last AV), y = hv_v_mps (human);
//   ARX_k: eq. (2) run OPEN LOOP on its own past outputs from zero history, driven by
//          the measured u (every value before the first row is 0; the runs start at rest);
//   target r_k = y_k - ARX_k, input a_{k-1} = (y_{k-1}, u_{k-1}) with the measured y.
// Pairs start at k = 4, so that every regressor of ARX_k is a logged sample rather
// than the assumed zero history, and then every `subsample`-th pair is kept.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/csv.h"
#include "models/arx.h"

namespace mixsim {

struct HitlRow {
  double t_s = 0.0;
  double av1_v_mps = 0.0, av1_a_mps2 = 0.0, av1_p_m = 0.0;
  double av2_v_mps = 0.0, av2_a_mps2 = 0.0, av2_p_m = 0.0;
  double hv_v_mps = 0.0, hv_a_mps2 = 0.0, hv_p_m = 0.0;
  double hv_pedal = 0.0;
};

// The HV running into the last AV: logged gap av2_p_m - hv_p_m below a threshold
// together with an HV speed drop no brake can produce.
struct HitlCollision {
  int row = 0;   // 0-based data row of the drop (the first row not kept when cut)
  int line = 0;  // its 1-based line in the file
  double t_s = 0.0;
  double gap_m = 0.0;            // smallest gap in the detection window
  double hv_v_before_mps = 0.0;  // the sample before the drop
  double hv_v_after_mps = 0.0;
};

struct HitlLoadOptions {
  // Cut the run at a detected collision (keep only the rows before it): after it the
  // last AV's logged speed no longer matches its position, so the model input is wrong.
  bool cut_at_collision = true;
  double collision_gap_m = 5.5;  // the logged gap still includes about a car length
  // Speed lost within `collision_window_samples` samples: 4 m/s in 3 samples is
  // > 13 m/s^2, beyond a car's ~10 m/s^2 of braking, so hard braking never triggers it.
  double collision_speed_drop_mps = 4.0;
  int collision_window_samples = 3;
  double min_step_s = 0.05;  // time steps outside [min, max] are reported
  double max_step_s = 0.15;
  double max_abs_accel_mps2 = 15.0;  // |acceleration| beyond this is reported as impossible
};

struct HitlRun {
  std::string name;           // file name without directories, used in warnings
  std::vector<HitlRow> rows;  // the rows kept (all, or those before a collision)
  int rows_in_file = 0;
  std::optional<HitlCollision> collision;
  bool cut = false;  // rows after the collision were dropped
  // Data defects found, one line each (time steps, impossible values, the collision,
  // unknown columns); returned, never printed.
  std::vector<std::string> warnings;

  std::vector<double> LastAvSpeed() const;  // u = av2_v_mps
  std::vector<double> HvSpeed() const;      // y = hv_v_mps
};

// Reads a run CSV. Missing, duplicated or empty columns, rows of the wrong length and
// fields that are not finite numbers throw ConfigError ("file:line:col: column: ...").
// Columns may come in any order; unknown columns are ignored with a warning.
HitlRun LoadHitlRun(const std::string& path, const HitlLoadOptions& options = {});
// The same on text already in memory; `source` names it in errors and warnings.
HitlRun ParseHitlRun(std::string_view csv, const std::string& source,
                     const HitlLoadOptions& options = {});
// The same on a table read by common/csv.h (its one rule for BOM, blanks and numbers).
HitlRun ParseHitlRun(const CsvTable& csv, const HitlLoadOptions& options = {});

// (2) from zero history: out[k] = f(out[k-1..k-4], u[k-1..k-4]), values before 0 are 0.
std::vector<double> ArxOpenLoop(const ArxCoefficients& arx, std::span<const double> u);

struct ResidualOptions {
  int first_sample = 4;  // first k used (see the header comment)
  int subsample = 5;     // keep every subsample-th pair (Sec. IV-B: ~20 % of the data)
  int offset = 0;        // ... starting at pair `offset`
};

struct ResidualSet {
  Eigen::MatrixXd inputs;   // n x 2: (v^H_{k-1}, v^{N_a}_{k-1}), measured
  Eigen::VectorXd targets;  // n: r_k = y_k - ARX_k, eq. (4)
  std::vector<int> sample;  // k of each pair within its run
};

ResidualSet BuildResiduals(const ArxCoefficients& arx, const HitlRun& run,
                           const ResidualOptions& options = {});
ResidualSet ConcatResiduals(const std::vector<ResidualSet>& sets);

}  // namespace mixsim
