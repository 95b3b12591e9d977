// Other "hosts" on this machine for tests of the distributed service: host h
// (1..count) is a network namespace joined to the test's own by a veth link,
// this side 10.S.h.1, the namespace's side 10.S.h.2 (S from the test's PID).
// Setting a link down keeps the TCP connections over it open with their data
// queued, so nothing but a call deadline notices: a cut-off machine. Needs
// root and `ip netns`; Make says why where namespaces cannot be made (for a
// GTEST_SKIP). The destructor deletes the namespaces, and their links with
// them; kill what runs inside first.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/support/binary_test.h"

namespace neuroaction::testing {

class NamespaceHosts {
 public:
  // `count` hosts, or nullptr with `why` when they cannot be made here.
  // `scratch`: a directory for the output of the `ip` commands.
  static std::unique_ptr<NamespaceHosts> Make(int count, const std::filesystem::path& scratch, std::string& why) {
    if (::geteuid() != 0) {
      why = "network namespaces need root";
      return nullptr;
    }
    if (RunShellIn(scratch, "command -v ip").exit_code != 0) {
      why = "the ip tool (iproute2) is not installed";
      return nullptr;
    }
    std::unique_ptr<NamespaceHosts> hosts(new NamespaceHosts(scratch));
    const std::string id = "na" + std::to_string(::getpid() % 40000);
    for (int h = 1; h <= count; ++h) {
      const std::string ns = id + "w" + std::to_string(h);
      const std::string veth = id + "v" + std::to_string(h);
      const CommandResult made = hosts->Run("ip netns add " + ns);
      if (made.exit_code != 0) {
        why = "cannot create a network namespace here: " + made.err;
        return nullptr;
      }
      hosts->namespaces_.push_back(ns);
      hosts->links_.push_back(veth);
      const CommandResult link =
          hosts->Run("ip link add " + veth + " type veth peer name eth0 netns " + ns + " && ip addr add " +
                     hosts->HostSideIp(h) + "/24 dev " + veth + " && ip link set " + veth + " up && ip netns exec " +
                     ns + " ip addr add " + hosts->Ip(h) + "/24 dev eth0 && ip netns exec " + ns +
                     " ip link set eth0 up && ip netns exec " + ns + " ip link set lo up");
      if (link.exit_code != 0) {
        why = "cannot link a network namespace with veth: " + link.err;
        return nullptr;
      }
    }
    return hosts;
  }

  ~NamespaceHosts() {
    for (const std::string& ns : namespaces_) {
      const CommandResult gone = Run("ip netns del " + ns);
      EXPECT_EQ(gone.exit_code, 0) << "ip netns del " << ns << ": " << gone.err;
    }
  }
  NamespaceHosts(const NamespaceHosts&) = delete;
  NamespaceHosts& operator=(const NamespaceHosts&) = delete;

  int count() const { return static_cast<int>(namespaces_.size()); }
  // Host h's address, as the test's namespace reaches it.
  std::string Ip(int h) const { return Subnet(h) + "2"; }
  // The argv prefix that runs a program on host h.
  std::vector<std::string> Exec(int h) const {
    return {"/usr/sbin/ip", "netns", "exec", namespaces_[static_cast<size_t>(h - 1)]};
  }
  // Host h's link to the test's namespace, set down (cut off) or up again.
  CommandResult SetLink(int h, bool up) const {
    return Run("ip link set " + links_[static_cast<size_t>(h - 1)] + (up ? " up" : " down"));
  }

 private:
  explicit NamespaceHosts(std::filesystem::path scratch)
      : scratch_(std::move(scratch)), subnet_(200 + static_cast<int>(::getpid() % 50)) {}

  std::string Subnet(int h) const { return "10." + std::to_string(subnet_) + "." + std::to_string(h) + "."; }
  std::string HostSideIp(int h) const { return Subnet(h) + "1"; }
  CommandResult Run(const std::string& command_line) const { return RunShellIn(scratch_, command_line); }

  std::filesystem::path scratch_;
  int subnet_;
  std::vector<std::string> namespaces_;
  std::vector<std::string> links_;
};

}  // namespace neuroaction::testing
