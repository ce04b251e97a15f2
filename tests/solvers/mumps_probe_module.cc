// A module (dlopen'ed by mumps_rtld_local_test.cc) that links wbp's solvers: it reports which
// MUMPS protection the IPOPT backend chose in the process that loaded it, and runs IPOPT
// solves in two threads at once, telling whether they overlapped.
#include "solvers/ipopt/mumps_guard.h"
#include "tests/solvers/concurrent_ipopt_solves.h"

extern "C" {

/// 0: wbp's dmumps_c override is in use; 1: whole-solve lock.
int wbp_mumps_probe_protection() {
  return wbp::IpoptMumpsProtection().protection == wbp::MumpsProtection::kInterposer ? 0 : 1;
}

const char* wbp_mumps_probe_reason() { return wbp::IpoptMumpsProtection().reason.c_str(); }

/// Runs `per_thread` HS071 solves in each of two threads; returns the number solved to the
/// optimum and writes 1 to *overlapped if two solves ever ran at once, else 0.
int wbp_mumps_probe_concurrent_solves(int per_thread, int* overlapped) {
  bool any = false;
  const int solved = wbp::solvers_testing::ConcurrentHs71Solves(per_thread, &any);
  *overlapped = any ? 1 : 0;
  return solved;
}

}  // extern "C"
