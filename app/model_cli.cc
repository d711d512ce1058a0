// The command-line side of `mixsim train` and `mixsim evaluate`; the commands
// themselves are in app/model_commands.cc.
#include "app/command.h"
#include "app/model_commands.h"

namespace mixsim {
namespace {

class TrainCli final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("train", "Train a human-driver model on driving logs");
    cmd->add_option("--type", a_.type, "Model: arx_gp (eq. 10a), idm (closed-loop IDM, profiles, OU), "
                    "gap_learned (idm plus a correction fitted on rollout error) or residual_gp (what a "
                    "controller learns online about a human against --prior)")
        ->capture_default_str()->check(CLI::IsMember({"arx_gp", "idm", "gap_learned", "residual_gp"}));
    cmd->add_option("--prior", a_.prior, "residual_gp: the human model file (idm or gap_learned) it is taken against");
    cmd->add_option("--prior-profile", a_.prior_profile, "residual_gp: that file's profile")->capture_default_str();
    cmd->add_option("--runs", a_.runs, "Run CSVs (data/hitl/ format)")->required()->expected(1, -1);
    cmd->add_option("--out", a_.out, "Model file to write (YAML)")->required();
    cmd->add_option("--inducing", a_.inducing, "FITC inducing points")->capture_default_str()
        ->check(CLI::Range(1, 10000));
    cmd->add_option("--eta", a_.eta, "residual_gp: the unexplained acceleration's OU from the prior's closed-loop fit "
                    "(prior) or learned with the GP (learned)")
        ->capture_default_str()->check(CLI::IsMember({"prior", "learned"}));
    cmd->add_option("--subsample", a_.subsample, "Keep every n-th residual pair")
        ->capture_default_str()->check(CLI::Range(1, 1000));
    cmd->add_option("--restarts", a_.restarts, "Hyperparameter optimiser restarts")
        ->capture_default_str()->check(CLI::Range(1, 100));
    seed_ = cmd->add_option("--seed", a_.seed, "Seed for restarts and k-means (arx_gp, default 1) or the "
                            "optimiser (idm and gap_learned, default 42)");
    cmd->add_flag("--keep-collisions", a_.keep_collisions, "Do not cut runs at a detected rear-end collision");
    cmd->add_option("--speed-gains", a_.speed_gains_per_s,
                    "gap_learned: the label's speed gains k_v [1/s] to select from (default 0.5 2)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--gap-gains", a_.gap_gains_per_s2,
                    "gap_learned: the label's gap gains k_p [1/s^2] to select from (default 0.05 0.2)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--ridges", a_.ridges, "gap_learned: the correction's ridges to select from (default 1 ... 1e6)")
        ->check(CLI::PositiveNumber);
    return cmd;
  }
  int Run() override {
    a_.seed_given = seed_->count() > 0;
    return TrainCommand(a_);
  }

 private:
  TrainArgs a_;
  CLI::Option* seed_ = nullptr;
};

class EvaluateCli final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("evaluate", "Score a driver model on driving logs");
    cmd->add_option("--model", a_.model, "Model file (YAML)")->required();
    cmd->add_option("--runs", a_.runs, "Run CSVs")->required()->expected(1, -1);
    cmd->add_option("--json", a_.json, "Also write the scores as JSON");
    cmd->add_flag("--leave-one-out", a_.leave_one_out,
                  "Also retrain without each run and score it (slow: one training per run)");
    cmd->add_flag("--keep-collisions", a_.keep_collisions, "Do not cut runs at a detected rear-end collision");
    cmd->add_option("--profile", a_.profile,
                    "idm and gap_learned models: pooled, or auto (the driver named by the run's file, else pooled)")
        ->capture_default_str()->check(CLI::IsMember({"pooled", "auto"}));
    return cmd;
  }
  int Run() override { return EvaluateCommand(a_); }

 private:
  EvaluateArgs a_;
};

}  // namespace

std::unique_ptr<CliCommand> MakeTrainCommand() { return std::make_unique<TrainCli>(); }
std::unique_ptr<CliCommand> MakeEvaluateCommand() { return std::make_unique<EvaluateCli>(); }

}  // namespace mixsim
