#include "solvers/ipopt/mumps_guard.h"

#include <dlfcn.h>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

/// The mutex every MUMPS call takes in wbp's dmumps_c override.
std::mutex& MumpsCallMutex() {
  static std::mutex mutex;
  return mutex;
}

/// Calls of the override made by this thread (the start-up check counts its own).
thread_local long override_calls_in_this_thread = 0;

}  // namespace

// IPOPT 3.14 puts a mutex around its MUMPS calls; for 3.11 wbp does the same by interposing
// dmumps_c: when libwbp_solvers precedes libdmumps_seq in the lookup scope of libipopt (it is
// loaded before IPOPT's own dependencies), this definition is the one IPOPT calls. It takes
// the lock and forwards to the real one (the next definition). Everything else in a solve
// (evaluations, line search) still runs in parallel.
extern "C" void dmumps_c(void* id) {
  using MumpsFunction = void (*)(void*);
  static const MumpsFunction real = [] {
    void* symbol = dlsym(RTLD_NEXT, "dmumps_c");
    if (symbol == nullptr) {
      std::fprintf(stderr, "wbp: cannot find MUMPS' dmumps_c behind wbp's override: %s\n",
                   dlerror());
      std::abort();
    }
    MumpsFunction function;
    std::memcpy(&function, &symbol, sizeof(function));
    return function;
  }();
  ++override_calls_in_this_thread;
  std::lock_guard<std::mutex> lock(MumpsCallMutex());
  real(id);
}

namespace wbp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// min (x - 1)^2 over x in [-10, 10]: enough for IPOPT to factor one KKT system with MUMPS.
class ProbeTnlp : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 1;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 1;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    x_l[0] = -10.0;
    x_u[0] = 10.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    x[0] = 0.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = (x[0] - 1.0) * (x[0] - 1.0);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    grad[0] = 2.0 * (x[0] - 1.0);
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      iRow[0] = 0;
      jCol[0] = 0;
    } else {
      values[0] = 2.0 * obj_factor;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}
};

/// The file of the object that defines `address` ("?" if dladdr cannot tell).
std::string ObjectOf(const void* address) {
  Dl_info info;
  if (address != nullptr && dladdr(address, &info) != 0 && info.dli_fname != nullptr)
    return info.dli_fname;
  return "?";
}

MumpsProtectionReport Check() {
  MumpsProtectionReport report;
  const long before = override_calls_in_this_thread;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  app->RethrowNonIpoptException(false);
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("linear_solver", "mumps");
  app->Options()->SetIntegerValue("max_iter", 5);
  Ipopt::ApplicationReturnStatus status = app->Initialize("");
  if (status == Ipopt::Solve_Succeeded) {
    Ipopt::SmartPtr<Ipopt::TNLP> probe = new ProbeTnlp();
    status = app->OptimizeTNLP(probe);
  }
  const bool called = override_calls_in_this_thread > before;

  void (*override_function)(void*) = &dmumps_c;
  void* override_address = nullptr;
  std::memcpy(&override_address, &override_function, sizeof(override_address));
  const std::string override_object = ObjectOf(override_address);
  const std::string global_object = ObjectOf(dlsym(RTLD_DEFAULT, "dmumps_c"));
  if (called) {
    report.protection = MumpsProtection::kInterposer;
    report.reason = "IPOPT calls wbp's dmumps_c override (in " + override_object +
                    "), which locks every MUMPS call";
  } else {
    report.protection = MumpsProtection::kWholeSolveLock;
    report.reason = "IPOPT does not call wbp's dmumps_c override (in " + override_object +
                    "; the process's global dmumps_c is in " + global_object +
                    ": wbp loaded with RTLD_LOCAL after IPOPT, or linked without exporting "
                    "it), so each IPOPT solve holds a process-wide lock from start to end";
  }
  return report;
}

std::mutex& WholeSolveMutex() {
  static std::mutex mutex;
  return mutex;
}

std::atomic<bool> force_whole_solve_lock{false};

}  // namespace

const MumpsProtectionReport& IpoptMumpsProtection() {
  static const MumpsProtectionReport report = Check();
  return report;
}

std::unique_lock<std::mutex> LockIpoptSolveIfNeeded() {
  if (IpoptMumpsProtection().protection == MumpsProtection::kInterposer &&
      !force_whole_solve_lock.load())
    return std::unique_lock<std::mutex>(WholeSolveMutex(), std::defer_lock);
  return std::unique_lock<std::mutex>(WholeSolveMutex());
}

void ForceIpoptWholeSolveLock(bool on) { force_whole_solve_lock.store(on); }

}  // namespace wbp
