#include "sim/plugin_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace mixsim {
namespace {

std::string ExecutableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

ControllerPlugin::~ControllerPlugin() {
  if (handle_) dlclose(handle_);
}

std::unique_ptr<Controller> ControllerPlugin::Create(const ControllerContext& ctx,
                                                     const Params& params) const {
  // Rethrow as exceptions made here: an exception object created inside the plugin
  // has its vtable in the plugin, and using it after the library is unloaded (as
  // happens while the stack unwinds past the last owner) would crash.
  try {
    return descriptor_->create(ctx, params);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()));
  } catch (const std::exception& e) {
    throw PluginError("controller plugin '" + std::string(descriptor_->name) +
                      "': creating the controller failed: " + e.what());
  }
}

bool PluginExists(const std::string& name, const std::vector<std::string>& dirs) {
  for (const std::string& dir : dirs) {
    if (std::filesystem::exists(std::filesystem::path(dir) / ("mixsim_controller_" + name + ".so"))) return true;
  }
  return false;
}

std::shared_ptr<ControllerPlugin> ControllerPlugin::Load(const std::string& name,
                                                         const std::vector<std::string>& dirs) {
  const std::string file = "mixsim_controller_" + name + ".so";
  const std::string prefix = "controller plugin '" + name + "': ";
  std::string tried;
  for (const std::string& dir : dirs) {
    const std::string path = (std::filesystem::path(dir) / file).lexically_normal().string();
    if (!std::filesystem::exists(path)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      throw PluginError(prefix + "cannot load " + path + ": " + dlerror());
    }
    std::shared_ptr<ControllerPlugin> plugin(new ControllerPlugin());
    plugin->handle_ = handle;
    plugin->path_ = path;
    dlerror();
    using DescriptorFn = const ControllerDescriptor* (*)();
    auto fn = reinterpret_cast<DescriptorFn>(dlsym(handle, MIXSIM_CONTROLLER_SYMBOL));
    if (!fn) {
      throw PluginError(prefix + path + " has no symbol " MIXSIM_CONTROLLER_SYMBOL
                        "; expected a library built with MIXSIM_DEFINE_CONTROLLER");
    }
    const ControllerDescriptor* d = fn();
    if (!d) throw PluginError(prefix + path + ": the descriptor is null");
    // Check the version first: a descriptor of another version may have another layout.
    if (d->api_version != kControllerApiVersion) {
      throw PluginError(prefix + path + ": API version mismatch; expected " +
                        std::to_string(kControllerApiVersion) + ", got " +
                        std::to_string(d->api_version) + " (rebuild the plugin against this mixsim)");
    }
    if (d->descriptor_size != sizeof(ControllerDescriptor)) {
      throw PluginError(prefix + path + ": descriptor size mismatch; expected " +
                        std::to_string(sizeof(ControllerDescriptor)) + " bytes, got " +
                        std::to_string(d->descriptor_size) + " (rebuild the plugin against this mixsim)");
    }
    if (!d->name || name != d->name || !d->create || !d->version) {
      throw PluginError(prefix + path + ": the descriptor names '" +
                        std::string(d->name ? d->name : "(null)") + "'; expected '" + name +
                        "' with a version and a factory");
    }
    plugin->descriptor_ = d;
    return plugin;
  }
  throw PluginError(prefix + "not found; tried " + (tried.empty() ? "no directory" : tried) +
                    " (add a directory with --plugin-dir or MIXSIM_PLUGIN_PATH)");
}

std::vector<std::string> PluginSearchPath(const std::vector<std::string>& extra) {
  std::vector<std::string> dirs = extra;
  if (const char* env = std::getenv("MIXSIM_PLUGIN_PATH")) {
    std::string s = env;
    for (size_t start = 0; start <= s.size();) {
      const size_t colon = s.find(':', start);
      const std::string part = s.substr(start, colon - start);
      if (!part.empty()) dirs.push_back(part);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  const std::string exe_dir = ExecutableDir();
  if (!exe_dir.empty()) dirs.push_back(exe_dir + "/../lib/mixsim/plugins");
  return dirs;
}

}  // namespace mixsim
