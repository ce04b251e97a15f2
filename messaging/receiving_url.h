#pragma once
/// @file
/// The LCM URL of a process that receives wbp's large messages (`wbp request`, `wbp listen`):
/// a trajectory result carries its plan (the walking trot's is 158 kB) and arrives in one burst
/// with the plan on WBP_PLAN, more than Linux's default UDP receive buffer (212992 bytes), so
/// one of them could be lost (docs/lcm.md "Large messages and bursts").

#include <string>

namespace wbp {

/// The receive buffer wbp's receiving clients ask for (bytes); the kernel caps it at
/// net.core.rmem_max.
inline constexpr int kReceiveBufferBytes = 4 << 20;

/// `url`, or where it is empty $LCM_DEFAULT_URL, or else LCM's default
/// "udpm://239.255.76.67:7667?ttl=0"; for a udpm URL without a recv_buf_size option, with
/// "recv_buf_size=<kReceiveBufferBytes>" added. Other providers (memq://, file://) unchanged.
std::string ReceivingLcmUrl(const std::string& url);

}  // namespace wbp
