#pragma once
/// @file
/// wbp's own sparse LDL^T for IPOPT's KKT systems, offered to IPOPT 3.11 through the MA27
/// calling convention of its linear-solver loader (HSLLoader.h, LSL_setMA27). IPOPT then
/// drives it exactly like HSL's MA27: MA27AD (analysis), MA27BD (factorisation, with the
/// number of negative eigenvalues for IPOPT's inertia correction), MA27CD (solve).
///
/// What it computes: P K P^T = L D L^T, with P the approximate minimum degree ordering
/// (SuiteSparse AMD) chosen once, at the analysis, and the supernodal factorisation of
/// supernodal_ldl.h (no pivoting). The inertia is that of D (Sylvester). A pivot that is zero,
/// not finite, or below kLdlRelativePivotFloor times the largest entry of its row is reported
/// as a singular matrix (MA27's INFO(1) = 3), which makes IPOPT regularise the system
/// (delta_c, delta_w) and factorise again.
///
/// Without pivoting the factorisation exists for every ordering only if the matrix is
/// quasi-definite ([H + delta_w I, J^T; J, -delta_c I] with H + delta_w I positive definite and
/// delta_c > 0, Vanderbei 1995); IPOPT's inertia correction moves it there when it is not.
///
/// Everything lives in the arrays IPOPT passes (IKEEP, IW, A), so the functions keep no state
/// and may run in several threads at once. Only the analysis and the first factorisation after
/// it allocate (the ordering's and the symbolic factorisation's workspace).

namespace wbp {

/// Makes wbp's LDL^T the "ma27" of IPOPT's linear-solver loader, for the whole process
/// (idempotent, thread-safe). IpoptSolver calls it for linear_solver = "ldl".
void RegisterLdlAsIpoptMa27();

}  // namespace wbp
