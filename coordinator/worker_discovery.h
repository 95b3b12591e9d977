// How the coordinator finds its workers, besides their own registration
// (coordinator_service.h):
//   --workers HOST:PORT,HOST:PORT,...  a static list, each entry one worker;
//   --workers dns:///NAME:PORT         every address NAME resolves to is a
//                                      worker (docker-compose replicas, a
//                                      Kubernetes headless Service), and NAME
//                                      is resolved again every few seconds,
//                                      so workers that appear are used and
//                                      workers that vanish are dropped.
// Entries of both kinds may be mixed in one list. Names are resolved with
// getaddrinfo on a background thread (not by gRPC's channel load balancing),
// so that each address is tracked, scheduled and reported as its own worker.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "coordinator/worker_registry.h"

namespace neuroaction::coordinator {

struct DnsWorkerName {
  std::string host;
  std::string port;
  std::string ToString() const { return "dns:///" + host + ":" + port; }
};

struct WorkerSources {
  std::vector<std::string> addresses;  // host:port, in flag order
  std::vector<DnsWorkerName> names;
  bool empty() const { return addresses.empty() && names.empty(); }
};

// Parses --workers. InvalidArgument naming the entry for an empty entry, a
// missing or non-numeric port, or another scheme than dns:///.
absl::StatusOr<WorkerSources> ParseWorkerSources(absl::string_view flag);

// Every TCP address `name` resolves to, as "IP:PORT" ("[IP]:PORT" for IPv6),
// sorted and without repeats. NotFound (with getaddrinfo's message) when it
// resolves to nothing.
absl::StatusOr<std::vector<std::string>> ResolveWorkerName(const DnsWorkerName& name);

// Feeds `registry` from `sources`: the static addresses at once, the DNS
// names now and then every refresh_seconds until destroyed.
class WorkerDiscovery {
 public:
  WorkerDiscovery(const WorkerSources& sources, WorkerRegistry& registry, double refresh_seconds);
  ~WorkerDiscovery();
  WorkerDiscovery(const WorkerDiscovery&) = delete;
  WorkerDiscovery& operator=(const WorkerDiscovery&) = delete;

 private:
  void ResolveLoop();
  void ResolveOnce();

  const WorkerSources sources_;
  WorkerRegistry& registry_;
  const double refresh_seconds_;
  std::map<std::string, std::vector<std::string>> resolved_;  // per name, its last good answer
  std::map<std::string, std::string> last_error_;             // per name, to log each new error once
  std::set<std::string> current_;                             // union of resolved_
  std::mutex mu_;
  std::condition_variable stop_signal_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace neuroaction::coordinator
