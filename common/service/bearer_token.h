// The cluster's shared secret on the wire: a client sends
// "authorization: Bearer TOKEN" with every call (an interceptor on its
// channel, so no call can forget it), and a server's services check it at
// the top of each of their handlers. Only our own services check it; the
// standard health and reflection services stay open, so that container and
// Kubernetes probes (which carry no token) keep working.
#pragma once

#include <memory>
#include <string>

#include "absl/strings/string_view.h"
#include "grpcpp/server_context.h"
#include "grpcpp/support/client_interceptor.h"
#include "grpcpp/support/status.h"

namespace neuroaction::service {

// The metadata key and the value's prefix (RFC 6750).
inline constexpr char kAuthorizationKey[] = "authorization";
inline constexpr char kBearerPrefix[] = "Bearer ";

class BearerTokenCheck {
 public:
  // No token: every call passes.
  BearerTokenCheck() = default;
  explicit BearerTokenCheck(std::string token) : token_(std::move(token)) {}

  // OK when no token is required or the call carries this one; otherwise
  // UNAUTHENTICATED saying what was missing or wrong (logged with the peer).
  // The comparison takes the same time wherever the tokens differ.
  grpc::Status Check(const grpc::ServerContext& context) const;

  bool required() const { return !token_.empty(); }

 private:
  std::string token_;
};

// Adds "authorization: Bearer TOKEN" to every call of the channels it is
// given to (grpc::experimental::CreateCustomChannelWithInterceptors).
std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface> BearerTokenInterceptor(
    const std::string& token);

// Equality of two strings in time that depends only on their lengths.
bool ConstantTimeEquals(absl::string_view a, absl::string_view b);

}  // namespace neuroaction::service
