// controllers/mpc/ipopt_qp_solver.cc: the cheap Ipopt clocks, as the loaded plugins see them.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

namespace mixsim {
namespace {

// Both MPC plugins replace Ipopt 3.11's getrusage()-based CpuTime() and SysTime()
// with cheap ones (controllers/mpc/ipopt_qp_solver.cc). That works only while each
// plugin exports them: libipopt, loaded as the plugin's dependency, then binds to the
// plugin's definitions, which come first in the plugin's lookup scope.
TEST(IpoptClock, MpcPluginsExportTheCheapClocks) {
  for (const char* name : {"gp_mpc", "nominal_mpc"}) {
    const std::string path = std::string(MIXSIM_PLUGIN_DIR) + "/mixsim_controller_" + name + ".so";
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(h, nullptr) << dlerror();
    Dl_info plugin{};
    ASSERT_NE(dladdr(dlsym(h, "mixsim_controller_descriptor"), &plugin), 0) << path;
    for (const char* sym : {"_ZN5Ipopt7CpuTimeEv", "_ZN5Ipopt7SysTimeEv"}) {
      void* f = dlsym(h, sym);
      ASSERT_NE(f, nullptr) << path << ": " << sym;
      Dl_info where{};
      ASSERT_NE(dladdr(f, &where), 0);
      EXPECT_EQ(where.dli_fbase, plugin.dli_fbase) << path << ": " << sym << " resolves to " << where.dli_fname;
    }
    auto sys_time = reinterpret_cast<double (*)()>(dlsym(h, "_ZN5Ipopt7SysTimeEv"));
    auto cpu_time = reinterpret_cast<double (*)()>(dlsym(h, "_ZN5Ipopt7CpuTimeEv"));
    EXPECT_EQ(sys_time(), 0.0);
    const double t0 = cpu_time();
    EXPECT_GT(t0, 0.0);
    EXPECT_GE(cpu_time(), t0);
    dlclose(h);
  }
}

}  // namespace
}  // namespace mixsim
