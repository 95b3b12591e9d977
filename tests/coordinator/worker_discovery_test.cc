#include "coordinator/worker_discovery.h"

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "coordinator/coordinator_service.h"
#include "gtest/gtest.h"

namespace neuroaction::coordinator {
namespace {

TEST(WorkerDiscoveryTest, ParsesStaticAddressesAndDnsNamesInOneList) {
  absl::StatusOr<WorkerSources> sources =
      ParseWorkerSources("10.0.0.1:50051, worker-b:7000,[::1]:9,dns:///workers.default.svc:50051");
  ASSERT_TRUE(sources.ok()) << sources.status();
  EXPECT_EQ(sources->addresses, (std::vector<std::string>{"10.0.0.1:50051", "worker-b:7000", "[::1]:9"}));
  ASSERT_EQ(sources->names.size(), 1u);
  EXPECT_EQ(sources->names[0].host, "workers.default.svc");
  EXPECT_EQ(sources->names[0].port, "50051");
  EXPECT_EQ(sources->names[0].ToString(), "dns:///workers.default.svc:50051");
}

TEST(WorkerDiscoveryTest, BadEntriesAreNamedInTheError) {
  struct Case {
    const char* flag;
    const char* message;
  };
  for (const Case& c : {Case{"10.0.0.1", "--workers entry '10.0.0.1': address '10.0.0.1': no port"},
                        Case{"a:1,,b:2", "has an empty entry"},
                        Case{"host:http", "the port is not a number in 0..65535"},
                        Case{"host:70000", "the port is not a number in 0..65535"},
                        Case{"host:0", "--workers entry 'host:0': port 0"},
                        Case{"dns:///workers", "--workers entry 'dns:///workers': address 'workers': no port"},
                        Case{"ipv4:///1.2.3.4:5", "the only scheme is dns:///"},
                        Case{":5", "no host"}}) {
    absl::StatusOr<WorkerSources> sources = ParseWorkerSources(c.flag);
    ASSERT_FALSE(sources.ok()) << c.flag;
    EXPECT_EQ(sources.status().code(), absl::StatusCode::kInvalidArgument) << c.flag;
    EXPECT_NE(sources.status().message().find(c.message), std::string::npos) << c.flag << ": " << sources.status();
  }
}

TEST(WorkerDiscoveryTest, ResolvesANameToEveryAddressWithItsPort) {
  absl::StatusOr<std::vector<std::string>> addresses = ResolveWorkerName(DnsWorkerName{"127.0.0.1", "4242"});
  ASSERT_TRUE(addresses.ok()) << addresses.status();
  EXPECT_EQ(*addresses, std::vector<std::string>{"127.0.0.1:4242"});
  absl::StatusOr<std::vector<std::string>> local = ResolveWorkerName(DnsWorkerName{"localhost", "4242"});
  ASSERT_TRUE(local.ok()) << local.status();
  EXPECT_NE(std::find(local->begin(), local->end(), "127.0.0.1:4242"), local->end());
  absl::StatusOr<std::vector<std::string>> missing =
      ResolveWorkerName(DnsWorkerName{"no-such-host.invalid", "4242"});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("resolving no-such-host.invalid"), std::string::npos);
}

// What discovery told the registry, in order.
class RecordingRegistry final : public WorkerRegistry {
 public:
  void AddWorker(const std::string& address, WorkerOrigin origin) override {
    std::lock_guard lock(mu_);
    events_.push_back("add " + address + (origin == WorkerOrigin::kDns ? " dns" : " static"));
  }
  void RemoveWorker(const std::string& address, WorkerOrigin, const std::string&) override {
    std::lock_guard lock(mu_);
    events_.push_back("remove " + address);
  }
  bool Heartbeat(const std::string&) override { return false; }
  double heartbeat_interval_seconds() const override { return 1; }
  std::vector<std::string> events() const {
    std::lock_guard lock(mu_);
    return events_;
  }

 private:
  mutable std::mutex mu_;
  std::vector<std::string> events_;
};

TEST(WorkerDiscoveryTest, StaticWorkersAreAddedAtOnceDnsOnesByTheResolverThread) {
  RecordingRegistry registry;
  {
    WorkerSources sources = ParseWorkerSources("a:1,dns:///127.0.0.1:7").value();
    WorkerDiscovery discovery(sources, registry, 0.05);
    for (int i = 0; i < 200 && registry.events().size() < 2; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    // Re-resolving an unchanged name adds nothing.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_EQ(registry.events(), (std::vector<std::string>{"add a:1 static", "add 127.0.0.1:7 dns"}));
}

TEST(WorkerDiscoveryTest, AWorkerRegisteringItsWildcardAddressIsReachedAtItsPeerAddress) {
  EXPECT_EQ(ReachableWorkerAddress("10.1.2.3:50051", "ipv4:10.9.9.9:4000").value(), "10.1.2.3:50051");
  EXPECT_EQ(ReachableWorkerAddress("0.0.0.0:50051", "ipv4:10.9.9.9:4000").value(), "10.9.9.9:50051");
  EXPECT_EQ(ReachableWorkerAddress("[::]:50051", "ipv6:[fd00::5]:4000").value(), "[fd00::5]:50051");
  absl::StatusOr<std::string> no_port = ReachableWorkerAddress("10.1.2.3", "ipv4:10.9.9.9:4000");
  ASSERT_FALSE(no_port.ok());
  EXPECT_NE(no_port.status().message().find("expected HOST:PORT with a port"), std::string::npos);
}

}  // namespace
}  // namespace neuroaction::coordinator
