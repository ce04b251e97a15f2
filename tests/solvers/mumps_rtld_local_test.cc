// wbp's dmumps_c override does not protect MUMPS when IPOPT was loaded into the process
// before wbp and wbp is loaded with RTLD_LOCAL (as by a plugin host): IPOPT's calls then bind to
// MUMPS' own dmumps_c. This test builds that situation (libipopt dlopen'ed RTLD_GLOBAL, then a
// module linking wbp's solvers dlopen'ed RTLD_LOCAL) and checks that the IPOPT backend notices
// and serialises whole solves instead: solves in two threads all succeed and never overlap.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

namespace {

template <typename Function>
Function Symbol(void* module, const char* name) {
  void* symbol = dlsym(module, name);
  Function function = nullptr;
  if (symbol != nullptr) function = reinterpret_cast<Function>(symbol);
  return function;
}

TEST(MumpsRtldLocalTest, FallsBackToAWholeSolveLock) {
  void* ipopt = dlopen(WBP_IPOPT_LIBRARY, RTLD_NOW | RTLD_GLOBAL);
  ASSERT_NE(ipopt, nullptr) << dlerror();
  void* module = dlopen(WBP_MUMPS_PROBE_MODULE, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(module, nullptr) << dlerror();
  auto protection = Symbol<int (*)()>(module, "wbp_mumps_probe_protection");
  auto reason = Symbol<const char* (*)()>(module, "wbp_mumps_probe_reason");
  auto solves = Symbol<int (*)(int, int*)>(module, "wbp_mumps_probe_concurrent_solves");
  ASSERT_TRUE(protection && reason && solves);

  EXPECT_EQ(protection(), 1) << reason();
  EXPECT_NE(std::string(reason()).find("does not call wbp's dmumps_c"), std::string::npos)
      << reason();
  int overlapped = -1;
  EXPECT_EQ(solves(5, &overlapped), 10);
  EXPECT_EQ(overlapped, 0);
}

}  // namespace
