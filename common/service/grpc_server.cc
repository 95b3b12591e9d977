#include "common/service/grpc_server.h"


#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "common/wire/request_validation.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/health_check_service_interface.h"
#include "grpcpp/security/server_credentials.h"
#include "grpcpp/server_builder.h"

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

absl::StatusOr<RunningServer> StartServer(const std::string& listen, const std::vector<grpc::Service*>& services) {
  std::string host;
  int port = 0;
  if (absl::Status status = SplitHostPort(listen, &host, &port); !status.ok()) return status;
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int selected_port = 0;
  builder.AddListeningPort(listen, grpc::InsecureServerCredentials(), &selected_port);
  builder.SetMaxReceiveMessageSize(wire::kMaxMessageBytes);
  builder.SetMaxSendMessageSize(wire::kMaxMessageBytes);
  for (grpc::Service* service : services) builder.RegisterService(service);
  RunningServer running;
  running.server = builder.BuildAndStart();
  if (running.server == nullptr || selected_port == 0) {
    return absl::UnavailableError(absl::StrCat("cannot listen on ", listen, " (address in use or not local?)"));
  }
  running.address = absl::StrCat(host, ":", selected_port);
  return running;
}

}  // namespace neuroaction::service
