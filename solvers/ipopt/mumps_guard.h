#pragma once
/// @file
/// Keeps two IPOPT solves in two threads from calling MUMPS at once. IPOPT 3.11 calls
/// sequential MUMPS without a lock and MUMPS is not re-entrant (its fake MPI layer and Fortran
/// module state are process-wide). wbp defines its own `dmumps_c` (the only MUMPS symbol
/// libipopt imports) that takes a process-wide mutex and forwards to MUMPS' one; that protects
/// only if it is the definition IPOPT's call binds to, which is not so when wbp's library is
/// loaded with RTLD_LOCAL after IPOPT, or linked so that the symbol is not exported. So the
/// first IPOPT solve of the process checks it: it runs a one-variable IPOPT solve and sees
/// whether the override was called. If it was not, every IPOPT solve holds one process-wide
/// mutex from start to end instead (solves are then serialised whole).

#include <mutex>
#include <string>

namespace wbp {

/// How IPOPT's calls into MUMPS are serialised.
enum class MumpsProtection {
  kInterposer,      ///< wbp's dmumps_c override locks every MUMPS call.
  kWholeSolveLock,  ///< Every IPOPT solve holds a process-wide lock from start to end.
};

/// What the start-up check found.
struct MumpsProtectionReport {
  MumpsProtection protection = MumpsProtection::kWholeSolveLock;
  /// Why, naming the library that defines the dmumps_c symbol seen by the process (dladdr).
  std::string reason;
};

/// The check's result, computed on the first call in the process (thread-safe; that call runs
/// a one-variable IPOPT solve).
const MumpsProtectionReport& IpoptMumpsProtection();

/// Locks the whole-solve mutex if the override does not protect MUMPS (or
/// ForceIpoptWholeSolveLock is on); returns an unlocked lock otherwise. IpoptSolver holds it
/// for the whole solve.
std::unique_lock<std::mutex> LockIpoptSolveIfNeeded();

/// Serialises IPOPT solves whole even where the override protects MUMPS (for a process that
/// shares MUMPS with other code, and for tests of the fallback). Process-wide.
void ForceIpoptWholeSolveLock(bool on);

}  // namespace wbp
