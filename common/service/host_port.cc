#include "common/service/host_port.h"

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace neuroaction::service {

absl::Status SplitHostPort(const std::string& address, std::string* host, int* port) {
  const size_t colon = address.rfind(':');
  const auto bad = [&address](const char* why) {
    return absl::InvalidArgumentError(absl::StrCat("address '", address, "': ", why, ", expected HOST:PORT"));
  };
  if (colon == std::string::npos) return bad("no port");
  *host = address.substr(0, colon);
  if (host->empty()) return bad("no host");
  if (host->front() == '[' && host->back() != ']') return bad("unclosed '[' around an IPv6 host");
  if (host->front() != '[' && host->find(':') != std::string::npos) return bad("an IPv6 host must be in brackets");
  if (!absl::SimpleAtoi(address.substr(colon + 1), port) || *port < 0 || *port > 65535) {
    return bad("the port is not a number in 0..65535");
  }
  return absl::OkStatus();
}

}  // namespace neuroaction::service
