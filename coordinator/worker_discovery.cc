#include "coordinator/worker_discovery.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <cstring>

#include "absl/strings/ascii.h"
#include "common/service/grpc_server.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

constexpr absl::string_view kDnsScheme = "dns:///";

// Splits "host:port" or "[v6]:port"; the host comes back without brackets.
absl::StatusOr<std::pair<std::string, std::string>> SplitWorkerAddress(absl::string_view entry,
                                                                       absl::string_view what) {
  std::string host;
  int port = 0;
  if (absl::Status s = service::SplitHostPort(std::string(entry), &host, &port); !s.ok() || port == 0) {
    return absl::InvalidArgumentError(absl::StrCat("--workers entry '", what, "': ",
                                                   s.ok() ? absl::string_view("port 0") : s.message(),
                                                   " (a worker is HOST:PORT or dns:///NAME:PORT)"));
  }
  if (host.size() >= 2 && host.front() == '[') host = host.substr(1, host.size() - 2);
  return std::make_pair(host, std::to_string(port));
}

}  // namespace

absl::StatusOr<WorkerSources> ParseWorkerSources(absl::string_view flag) {
  WorkerSources sources;
  for (absl::string_view raw : absl::StrSplit(flag, ',')) {
    const absl::string_view entry = absl::StripAsciiWhitespace(raw);
    if (entry.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("--workers '", flag, "' has an empty entry: expected HOST:PORT,HOST:PORT,... or "
                       "dns:///NAME:PORT"));
    }
    if (absl::StartsWith(entry, kDnsScheme)) {
      absl::StatusOr<std::pair<std::string, std::string>> parts =
          SplitWorkerAddress(entry.substr(kDnsScheme.size()), entry);
      if (!parts.ok()) return parts.status();
      sources.names.push_back(DnsWorkerName{parts->first, parts->second});
      continue;
    }
    if (absl::StrContains(entry, "://") || absl::StrContains(entry, ":/")) {
      return absl::InvalidArgumentError(absl::StrCat("--workers entry '", entry,
                                                     "': the only scheme is dns:/// (dns:///NAME:PORT)"));
    }
    absl::StatusOr<std::pair<std::string, std::string>> parts = SplitWorkerAddress(entry, entry);
    if (!parts.ok()) return parts.status();
    sources.addresses.emplace_back(entry);
  }
  return sources;
}

absl::StatusOr<std::vector<std::string>> ResolveWorkerName(const DnsWorkerName& name) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int error = ::getaddrinfo(name.host.c_str(), name.port.c_str(), &hints, &found); error != 0) {
    return absl::NotFoundError(absl::StrCat("resolving ", name.host, ": ", ::gai_strerror(error)));
  }
  std::vector<std::string> addresses;
  for (const addrinfo* entry = found; entry != nullptr; entry = entry->ai_next) {
    char text[INET6_ADDRSTRLEN] = {};
    if (entry->ai_family == AF_INET) {
      const auto* v4 = reinterpret_cast<const sockaddr_in*>(entry->ai_addr);
      if (::inet_ntop(AF_INET, &v4->sin_addr, text, sizeof(text)) == nullptr) continue;
      addresses.push_back(absl::StrCat(text, ":", name.port));
    } else if (entry->ai_family == AF_INET6) {
      const auto* v6 = reinterpret_cast<const sockaddr_in6*>(entry->ai_addr);
      if (::inet_ntop(AF_INET6, &v6->sin6_addr, text, sizeof(text)) == nullptr) continue;
      addresses.push_back(absl::StrCat("[", text, "]:", name.port));
    }
  }
  ::freeaddrinfo(found);
  std::sort(addresses.begin(), addresses.end());
  addresses.erase(std::unique(addresses.begin(), addresses.end()), addresses.end());
  if (addresses.empty()) return absl::NotFoundError(absl::StrCat("resolving ", name.host, ": no TCP address"));
  return addresses;
}

WorkerDiscovery::WorkerDiscovery(const WorkerSources& sources, WorkerRegistry& registry, double refresh_seconds)
    : sources_(sources), registry_(registry), refresh_seconds_(refresh_seconds) {
  for (const std::string& address : sources_.addresses) registry_.AddWorker(address, WorkerOrigin::kStatic);
  if (!sources_.names.empty()) thread_ = std::thread([this] { ResolveLoop(); });
}

WorkerDiscovery::~WorkerDiscovery() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  stop_signal_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void WorkerDiscovery::ResolveLoop() {
  std::unique_lock lock(mu_);
  while (!stopping_) {
    lock.unlock();
    ResolveOnce();
    lock.lock();
    stop_signal_.wait_for(lock, std::chrono::duration<double>(refresh_seconds_), [this] { return stopping_; });
  }
}

void WorkerDiscovery::ResolveOnce() {
  for (const DnsWorkerName& name : sources_.names) {
    const std::string key = name.ToString();
    absl::StatusOr<std::vector<std::string>> addresses = ResolveWorkerName(name);
    if (!addresses.ok()) {
      // Keep the last good answer: a resolver hiccup must not drop workers.
      const std::string message(addresses.status().message());
      if (last_error_[key] != message) {
        spdlog::warn("{}: {}; keeping its {} known addresses, trying again every {} s", key, message,
                     resolved_[key].size(), refresh_seconds_);
        last_error_[key] = message;
      }
      continue;
    }
    last_error_.erase(key);
    if (resolved_[key] != *addresses) {
      spdlog::info("{} resolves to {} addresses: {}", key, addresses->size(), absl::StrJoin(*addresses, ", "));
      resolved_[key] = *addresses;
    }
  }
  std::set<std::string> now;
  for (const auto& [key, addresses] : resolved_) now.insert(addresses.begin(), addresses.end());
  for (const std::string& address : now) {
    if (!current_.contains(address)) registry_.AddWorker(address, WorkerOrigin::kDns);
  }
  for (const std::string& address : current_) {
    if (!now.contains(address)) {
      registry_.RemoveWorker(address, WorkerOrigin::kDns, "no longer among the addresses its DNS name resolves to");
    }
  }
  current_ = std::move(now);
}

}  // namespace neuroaction::coordinator
