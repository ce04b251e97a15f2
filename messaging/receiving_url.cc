#include "messaging/receiving_url.h"

#include <cstdlib>

namespace wbp {

std::string ReceivingLcmUrl(const std::string& url) {
  std::string out = url;
  if (out.empty()) {
    const char* env = std::getenv("LCM_DEFAULT_URL");
    out = env && *env ? env : "udpm://239.255.76.67:7667?ttl=0";
  }
  if (out.rfind("udpm://", 0) != 0 || out.find("recv_buf_size=") != std::string::npos) return out;
  out += out.find('?') == std::string::npos ? '?' : '&';
  out += "recv_buf_size=" + std::to_string(kReceiveBufferBytes);
  return out;
}

}  // namespace wbp
