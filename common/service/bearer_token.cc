#include "common/service/bearer_token.h"

#include <algorithm>
#include <utility>

#include "absl/strings/match.h"
#include "spdlog/spdlog.h"

namespace neuroaction::service {
namespace {

grpc::Status Refuse(const grpc::ServerContext& context, const std::string& why) {
  spdlog::warn("refused a call from {}: {}", context.peer(), why);
  return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, why);
}

class AddToken final : public grpc::experimental::Interceptor {
 public:
  explicit AddToken(const std::string* header) : header_(header) {}
  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(grpc::experimental::InterceptionHookPoints::PRE_SEND_INITIAL_METADATA)) {
      methods->GetSendInitialMetadata()->emplace(kAuthorizationKey, *header_);
    }
    methods->Proceed();
  }

 private:
  const std::string* header_;  // owned by the factory, which the channel keeps
};

class AddTokenFactory final : public grpc::experimental::ClientInterceptorFactoryInterface {
 public:
  explicit AddTokenFactory(const std::string& token) : header_(kBearerPrefix + token) {}
  grpc::experimental::Interceptor* CreateClientInterceptor(grpc::experimental::ClientRpcInfo*) override {
    return new AddToken(&header_);
  }

 private:
  const std::string header_;
};

}  // namespace

bool ConstantTimeEquals(absl::string_view a, absl::string_view b) {
  // Every byte of the longer one is looked at, whatever differs first.
  const size_t length = std::max(a.size(), b.size());
  unsigned difference = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < length; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    difference |= static_cast<unsigned>(x ^ y);
  }
  return difference == 0;
}

grpc::Status BearerTokenCheck::Check(const grpc::ServerContext& context) const {
  if (token_.empty()) return grpc::Status::OK;
  const auto& metadata = context.client_metadata();
  const auto found = metadata.find(kAuthorizationKey);
  if (found == metadata.end()) {
    return Refuse(context,
                  "this server requires a bearer token and the call carried none (give the client --token-file with "
                  "the cluster's token)");
  }
  const absl::string_view value(found->second.data(), found->second.size());
  if (!absl::StartsWith(value, kBearerPrefix)) {
    return Refuse(context, "the call's 'authorization' metadata is not 'Bearer TOKEN'");
  }
  if (!ConstantTimeEquals(value.substr(sizeof(kBearerPrefix) - 1), token_)) {
    return Refuse(context, "wrong bearer token (the client's --token-file does not hold this server's token)");
  }
  return grpc::Status::OK;
}

std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface> BearerTokenInterceptor(
    const std::string& token) {
  return std::make_unique<AddTokenFactory>(token);
}

}  // namespace neuroaction::service
