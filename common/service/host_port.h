// HOST:PORT addresses as our flags take them (--listen, --advertise,
// registered worker addresses).
#pragma once

#include <string>

#include "absl/status/status.h"

namespace neuroaction::service {

// Splits HOST:PORT (IPv6 hosts in brackets) into its host and port;
// InvalidArgument naming the address otherwise. The port may be 0.
absl::Status SplitHostPort(const std::string& address, std::string* host, int* port);

}  // namespace neuroaction::service
