#include "app/sweep/sweep_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/format.h"
#include "common/text_file.h"
#include "sim/output.h"

namespace mixsim::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

[[noreturn]] void BadPlan(const std::string& file, const std::string& what) {
  throw ConfigError(SourceMark{file, 0, 0}, "", what);
}

template <typename T>
T Get(const Json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) BadPlan(file, std::string(key) + ": missing; expected a plan written by `mixsim sweep plan`");
  try {
    return j.at(key).get<T>();
  } catch (const Json::exception&) {
    BadPlan(file, std::string(key) + ": has the wrong type; expected a plan written by `mixsim sweep plan`");
  }
}

}  // namespace

std::string PlanToJson(const Plan& p) {
  Json j;
  j["mixsim_version"] = p.mixsim_version;
  j["git_revision"] = p.git_revision;
  j["name"] = p.name;
  j["description"] = p.description;
  j["sweep_file"] = p.sweep_file;
  j["sweep_sha256"] = p.sweep_sha256;
  j["cwd"] = p.cwd;
  j["axes"] = p.axes;
  j["metrics"] = p.metrics;
  j["plugin_dirs"] = p.plugin_dirs;
  j["inputs"] = Json::array();
  for (const InputFile& f : p.inputs) j["inputs"].push_back({{"file", f.file}, {"sha256", f.sha256}});
  j["runs"] = Json::array();
  for (size_t i = 0; i < p.runs.size(); ++i) {
    const PlannedRun& r = p.runs[i];
    Json axes = Json::object();
    for (size_t a = 0; a < p.axes.size(); ++a) axes[p.axes[a]] = r.axis_values[a];
    j["runs"].push_back({{"index", r.index},
                         {"world", r.world},
                         {"label", r.label},
                         {"controller", r.controller},
                         {"axes", axes},
                         {"overrides", r.overrides},
                         {"seed", r.seed},
                         {"p_def", std::isnan(p.p_def[i]) ? Json(nullptr) : Json(p.p_def[i])},
                         {"steps", p.steps[i]}});
  }
  return j.dump(1) + "\n";
}

Plan ReadPlan(const std::string& dir) {
  const std::string file = (fs::path(dir) / kPlanJson).string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw ConfigError(SourceMark{dir, 0, 0}, "",
                      "expected a sweep directory made by `mixsim sweep plan` (with plan.json), got " +
                          std::string(fs::is_directory(dir, ec) ? "a directory without one" : "no such directory"));
  }
  const Json j = Json::parse(ReadTextFile(file, "cannot read the plan"), nullptr, false);
  if (j.is_discarded()) BadPlan(file, "expected JSON written by `mixsim sweep plan`, got text that does not parse");
  Plan p;
  p.mixsim_version = Get<std::string>(j, "mixsim_version", file);
  p.git_revision = Get<std::string>(j, "git_revision", file);
  p.name = Get<std::string>(j, "name", file);
  p.description = Get<std::string>(j, "description", file);
  p.sweep_file = Get<std::string>(j, "sweep_file", file);
  p.sweep_sha256 = Get<std::string>(j, "sweep_sha256", file);
  p.cwd = Get<std::string>(j, "cwd", file);
  p.axes = Get<std::vector<std::string>>(j, "axes", file);
  p.metrics = Get<std::vector<std::string>>(j, "metrics", file);
  p.plugin_dirs = Get<std::vector<std::string>>(j, "plugin_dirs", file);
  for (const Json& f : Get<Json>(j, "inputs", file)) {
    p.inputs.push_back({Get<std::string>(f, "file", file), Get<std::string>(f, "sha256", file)});
  }
  for (const Json& r : Get<Json>(j, "runs", file)) {
    PlannedRun run;
    run.index = Get<int>(r, "index", file);
    if (run.index != static_cast<int>(p.runs.size())) BadPlan(file, "runs: expected the indices 0, 1, 2, ... in order");
    run.world = Get<std::string>(r, "world", file);
    run.label = Get<std::string>(r, "label", file);
    run.controller = Get<std::string>(r, "controller", file);
    const Json axes = Get<Json>(r, "axes", file);
    for (const std::string& a : p.axes) run.axis_values.push_back(Get<std::string>(axes, a.c_str(), file));
    run.overrides = Get<std::vector<std::string>>(r, "overrides", file);
    run.seed = Get<std::uint64_t>(r, "seed", file);
    const Json pd = Get<Json>(r, "p_def", file);
    p.p_def.push_back(pd.is_number() ? pd.get<double>() : NAN);
    p.steps.push_back(Get<std::int64_t>(r, "steps", file));
    p.runs.push_back(std::move(run));
  }
  return p;
}

void WritePlanDirectory(const std::string& dir, const Plan& p) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    throw ConfigError(SourceMark{dir, 0, 0}, "",
                      "already exists; expected a new directory (a plan is written once: resume it with `mixsim "
                      "sweep resume`, or plan into another directory)");
  }
  OutputDirectory out(dir, false);
  out.Write(kPlanJson, PlanToJson(p));
  fs::create_directories(fs::path(out.staging_dir()) / kRunsDir);
  out.Commit();
}

std::string RunDirName(int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", index);
  return buf;
}

std::string RunDir(const std::string& dir, int index) {
  return (fs::path(dir) / kRunsDir / RunDirName(index)).string();
}

namespace {
std::string FailurePath(const std::string& dir, int index) {
  return (fs::path(dir) / kRunsDir / (RunDirName(index) + ".failed.json")).string();
}
}  // namespace

RunState StateOf(const std::string& dir, int index) {
  std::error_code ec;
  if (fs::is_regular_file(fs::path(RunDir(dir, index)) / "manifest.json", ec)) return RunState::kComplete;
  if (fs::exists(FailurePath(dir, index), ec)) return RunState::kFailed;
  return RunState::kPending;
}

std::optional<Failure> ReadFailure(const std::string& dir, int index) {
  std::ifstream in(FailurePath(dir, index), std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  const Json j = Json::parse(s.str(), nullptr, false);
  Failure f;
  if (j.is_object()) {
    f.exit_code = j.value("exit_code", 1);
    f.message = j.value("message", std::string());
  }
  return f;
}

void WriteFailure(const std::string& dir, int index, const Failure& f) {
  Json j;
  j["index"] = index;
  j["exit_code"] = f.exit_code;
  j["message"] = f.message;
  WriteFileAtomically(FailurePath(dir, index), j.dump(1) + "\n");
}

void RemoveFailure(const std::string& dir, int index) {
  std::error_code ec;
  fs::remove(FailurePath(dir, index), ec);
}

void RemoveDebris(const std::string& dir, int index) {
  // OutputDirectory's temporaries are ".<name>.tmp-*" next to the run directory.
  const std::string prefix = "." + RunDirName(index) + ".tmp";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / kRunsDir, ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
  }
}

void AppendEvent(const std::string& dir, const std::string& what) {
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::system_clock::now().time_since_epoch()).count();
  const std::string line = std::to_string(ms) + " " + host + ":" + std::to_string(getpid()) + " " + what + "\n";
  const int fd = open((fs::path(dir) / kEventsLog).c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;  // the log is for people; a run does not fail for it
  const ssize_t n = write(fd, line.data(), line.size());
  (void)n;
  close(fd);
}

std::vector<int> StartedRuns(const std::string& dir) {
  std::ifstream in(fs::path(dir) / kEventsLog);
  std::vector<int> out;
  std::string stamp, who, what;
  int index;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    if (s >> stamp >> who >> what >> index && what == "start") out.push_back(index);
  }
  return out;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw ConfigError(SourceMark{path, 0, 0}, "", "cannot write; expected a writable directory");
    }
  }
  fs::rename(tmp, target);
}

DirectoryLock::DirectoryLock(const std::string& dir) {
  fd_ = open((fs::path(dir) / kLockFile).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0 || flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    throw ConfigError(SourceMark{dir, 0, 0}, "",
                      "is being run by another `mixsim sweep` process; expected one runner per sweep directory");
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace mixsim::sweep
