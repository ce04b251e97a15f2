#include "solvers/ipopt/ldl_ma27.h"

#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

extern "C" {
#include <suitesparse/amd.h>
}

#include "IpTypes.hpp"
// IpTypes.hpp first: HSLLoader.h needs its FORTRAN_INTEGER_TYPE.
#include "HSLLoader.h"
#include "solvers/ipopt/supernodal_ldl.h"

namespace wbp {
namespace {

// MA27's argument conventions (HSL's documentation of MA27): Fortran, 1-based triplets
// (IRN, ICN) of one triangle, values in A(1..NZ); INFO(1) the status, INFO(2) its detail,
// INFO(5)/INFO(6) the real/integer storage the factorisation needs, INFO(15) the number of
// negative eigenvalues. Only what IPOPT's Ma27TSolverInterface reads is filled in.
constexpr int kInfoFlag = 0, kInfoDetail = 1, kInfoRealNeed = 4, kInfoIntNeed = 5,
              kInfoNegativeEigenvalues = 14;
constexpr int kFlagSingular = 3, kFlagIntSpace = -3, kFlagRealSpace = -4, kFlagBadInput = -1;

// IKEEP (3 N ints, written by the analysis, read by the factorisation): the ordering P in the
// first N, then the analysis' id (two ints).
// IW (LIW ints, kept between a factorisation and its solves): an adapter header (magic, id,
// N, NZ, the double storage needed, the solve's workspace), then the factor's structure
// (supernodal_ldl.h).
// A (LA doubles): the values (NZ, IPOPT's), then the factor.
constexpr int kMagic = 0x77627032;  // "wbp2"
enum AdapterHeader {
  kMagicAt,
  kIdLow,
  kIdHigh,
  kDimension,
  kNonzeros,
  kRealsNeeded,
  kSolveWork,
  kAdapterHeaderSize
};

std::atomic<std::uint32_t> next_analysis_id{1};

bool FitsInt(std::int64_t value) { return value <= std::numeric_limits<int>::max(); }

extern "C" void WbpLdlMa27Id(int* icntl, double* cntl) {
  for (int i = 0; i < 30; ++i) icntl[i] = 0;
  for (int i = 0; i < 5; ++i) cntl[i] = 0.0;
}

// Analysis: the AMD ordering, and the storage the factorisation will need.
extern "C" void WbpLdlMa27Ad(int* N, int* NZ, const int* IRN, const int* ICN, int* /*IW*/,
                             int* /*LIW*/, int* IKEEP, int* /*IW1*/, int* NSTEPS, int* IFLAG,
                             int* /*ICNTL*/, double* /*CNTL*/, int* INFO, double* OPS) {
  const int n = *N, nz = *NZ;
  for (int i = 0; i < 20; ++i) INFO[i] = 0;
  *IFLAG = 0;
  auto fail = [&](int flag) { INFO[kInfoFlag] = *IFLAG = flag; };
  if (n < 1 || nz < 0) return fail(kFlagBadInput);
  for (int t = 0; t < nz; ++t) {
    if (IRN[t] < 1 || IRN[t] > n || ICN[t] < 1 || ICN[t] > n) return fail(kFlagBadInput);
  }
  // The pattern as CSC (column j = ICN), for AMD, which orders A + A^T, ignores the diagonal
  // and accepts duplicates.
  std::vector<int> ap(n + 1, 0), ai(nz);
  for (int t = 0; t < nz; ++t) ++ap[ICN[t]];
  for (int j = 0; j < n; ++j) ap[j + 1] += ap[j];
  std::vector<int> next(ap.begin(), ap.end() - 1);
  for (int t = 0; t < nz; ++t) ai[next[ICN[t] - 1]++] = IRN[t] - 1;
  const int status = amd_order(n, ap.data(), ai.data(), IKEEP, nullptr, nullptr);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) return fail(kFlagBadInput);
  SupernodalLdlSizes sizes;
  if (!AnalyzeSupernodalLdl(n, nz, IRN, ICN, true, IKEEP, &sizes)) return fail(kFlagBadInput);
  const std::uint32_t id = next_analysis_id.fetch_add(1);
  IKEEP[n] = static_cast<int>(id & 0xffffu);
  IKEEP[n + 1] = static_cast<int>(id >> 16);
  const std::int64_t ints = kAdapterHeaderSize + sizes.ints;
  if (!FitsInt(ints) || !FitsInt(sizes.reals)) return fail(kFlagIntSpace);
  INFO[kInfoRealNeed] = static_cast<int>(sizes.reals);
  INFO[kInfoIntNeed] = static_cast<int>(ints);
  *NSTEPS = 1;  // IPOPT sizes MA27CD's IW1 by it; the solve does not use IW1.
  *OPS = sizes.flops;
}

// Factorisation: LDL^T of the ordered matrix, its inertia, and singular pivots.
extern "C" void WbpLdlMa27Bd(int* N, int* NZ, const int* IRN, const int* ICN, double* A, int* LA,
                             int* IW, int* LIW, int* IKEEP, int* /*NSTEPS*/, int* MAXFRT,
                             int* /*IW1*/, int* /*ICNTL*/, double* /*CNTL*/, int* INFO) {
  const int n = *N, nz = *NZ;
  for (int i = 0; i < 20; ++i) INFO[i] = 0;
  // The structure is built on the first factorisation after an analysis and kept in IW for
  // the next ones (IPOPT hands MA27BD a new IW after the analysis).
  const bool structure_current = *LIW >= kAdapterHeaderSize && IW[kMagicAt] == kMagic &&
                                 IW[kIdLow] == IKEEP[n] && IW[kIdHigh] == IKEEP[n + 1] &&
                                 IW[kDimension] == n && IW[kNonzeros] == nz;
  if (!structure_current) {
    if (*LIW >= kAdapterHeaderSize) IW[kMagicAt] = 0;
    SupernodalLdlSizes sizes;
    if (!AnalyzeSupernodalLdl(n, nz, IRN, ICN, true, IKEEP, &sizes)) {
      INFO[kInfoFlag] = kFlagBadInput;
      return;
    }
    const std::int64_t ints = kAdapterHeaderSize + sizes.ints;
    if (!FitsInt(ints) || !FitsInt(sizes.reals)) {
      INFO[kInfoFlag] = kFlagBadInput;
      return;
    }
    if (*LIW < ints) {
      INFO[kInfoFlag] = kFlagIntSpace;
      INFO[kInfoDetail] = static_cast<int>(ints);
      return;
    }
    BuildSupernodalLdl(n, nz, IRN, ICN, true, IKEEP, sizes, IW + kAdapterHeaderSize);
    IW[kIdLow] = IKEEP[n];
    IW[kIdHigh] = IKEEP[n + 1];
    IW[kDimension] = n;
    IW[kNonzeros] = nz;
    IW[kRealsNeeded] = static_cast<int>(sizes.reals);
    IW[kSolveWork] = n + sizes.max_rows;
    IW[kMagicAt] = kMagic;
  }
  if (*LA < IW[kRealsNeeded]) {
    INFO[kInfoFlag] = kFlagRealSpace;
    INFO[kInfoDetail] = IW[kRealsNeeded];
    return;
  }
  *MAXFRT = IW[kSolveWork];  // IPOPT gives MA27CD a W of MAXFRT doubles: the solve's workspace.
  const LdlFactorization result = FactorizeSupernodalLdl(IW + kAdapterHeaderSize, A);
  INFO[kInfoNegativeEigenvalues] = result.negative_pivots;
  if (result.singular) {
    INFO[kInfoFlag] = kFlagSingular;
    INFO[kInfoDetail] = result.pivots_done;
  }
}

// Solve: RHS <- K^-1 RHS with the factorisation in A and IW.
extern "C" void WbpLdlMa27Cd(int* /*N*/, double* A, int* /*LA*/, int* IW, int* /*LIW*/, double* W,
                             int* /*MAXFRT*/, double* RHS, int* /*IW1*/, int* /*NSTEPS*/,
                             int* /*ICNTL*/, double* /*CNTL*/) {
  SolveSupernodalLdl(IW + kAdapterHeaderSize, A, RHS, W);
}

}  // namespace

void RegisterLdlAsIpoptMa27() {
  static std::once_flag once;
  std::call_once(once,
                 [] { LSL_setMA27(&WbpLdlMa27Ad, &WbpLdlMa27Bd, &WbpLdlMa27Cd, &WbpLdlMa27Id); });
}

}  // namespace wbp
