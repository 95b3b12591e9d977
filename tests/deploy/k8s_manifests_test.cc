// The Kubernetes manifests in deploy/k8s (and its TLS overlay deploy/k8s-tls),
// rendered by `kubectl kustomize` as a user's `kubectl apply -k` would, checked
// against the API schema (tests/deploy/k8s_schema_check.py) and for the wiring
// between the objects; the overlay's commands and probes are also run for real.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/deploy/deploy_support.h"
#include "tests/support/binary_test.h"
#include "tests/support/child_process.h"
#include "tests/support/test_certificates.h"

namespace {

using nlohmann::json;

const std::string kSource = NEUROACTION_SOURCE_DIR;
const std::string kChecker = "/usr/bin/python3 " + kSource + "/tests/deploy/k8s_schema_check.py";

// Renders one kustomization directory of deploy/ into objects_ ("Kind/name").
class RenderedManifests : public neuroaction::testing::BinaryTest {
 protected:
  void Render(const std::string& directory) {
    if (RunShell("command -v kubectl").exit_code != 0) {
      GTEST_SKIP() << "kubectl is not installed (deploy/install-deps.sh installs Debian's kubernetes-client)";
    }
    if (RunShell("/usr/bin/python3 -c 'import kubernetes, yaml'").exit_code != 0) {
      GTEST_SKIP() << "the schema check needs /usr/bin/python3 with python3-kubernetes (deploy/install-deps.sh)";
    }
    const neuroaction::testing::CommandResult built =
        RunShell("kubectl kustomize " + kSource + "/" + directory + " > " + Path("rendered.yaml"));
    ASSERT_EQ(built.exit_code, 0) << built.err;
    const neuroaction::testing::CommandResult checked = RunShell(kChecker + " --json " + Path("rendered.yaml"));
    ASSERT_EQ(checked.exit_code, 0) << checked.err;
    for (json& object : json::parse(checked.out)) {
      objects_[object["kind"].get<std::string>() + "/" + object["metadata"]["name"].get<std::string>()] = object;
    }
  }

  const json& Object(const std::string& kind, const std::string& name) {
    for (const auto& [key, object] : objects_) {
      if (object["kind"] == kind && object["metadata"]["name"].get<std::string>().rfind(name, 0) == 0) return object;
    }
    ADD_FAILURE() << "no " << kind << " named " << name << "*";
    static const json empty = json::object();
    return empty;
  }

  std::map<std::string, json> objects_;
};

class K8sManifestsTest : public RenderedManifests {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    Render("deploy/k8s");
  }
};

TEST_F(K8sManifestsTest, KustomizeRendersSchemaValidObjects) {
  std::vector<std::string> keys;
  for (const auto& [key, object] : objects_) keys.push_back(key);
  // The generated ConfigMap's name ends in a hash of its content.
  ASSERT_EQ(keys.size(), 6u);
  const std::string prefix = "ConfigMap/neuroaction-experiment-";
  ASSERT_EQ(keys[0].rfind(prefix, 0), 0u) << keys[0];
  EXPECT_EQ(keys[0].size(), prefix.size() + 10) << keys[0];
  keys[0] = "ConfigMap/neuroaction-experiment-HASH";
  EXPECT_EQ(keys, (std::vector<std::string>{"ConfigMap/neuroaction-experiment-HASH", "Deployment/neuroaction-worker",
                                            "Job/neuroaction-coordinator", "PersistentVolumeClaim/neuroaction-runs",
                                            "Service/neuroaction-coordinator", "Service/neuroaction-worker"}));
}

TEST_F(K8sManifestsTest, WorkersSitBehindAHeadlessServiceTheCoordinatorResolves) {
  const json& service = Object("Service", "neuroaction-worker");
  const json& deployment = Object("Deployment", "neuroaction-worker");
  EXPECT_EQ(service["spec"]["clusterIP"], "None");
  EXPECT_EQ(service["spec"]["selector"], deployment["spec"]["template"]["metadata"]["labels"]);
  EXPECT_EQ(deployment["spec"]["selector"]["matchLabels"], deployment["spec"]["template"]["metadata"]["labels"]);
  const json& port = service["spec"]["ports"][0];
  const json& worker = deployment["spec"]["template"]["spec"]["containers"][0];
  EXPECT_EQ(port["targetPort"], worker["ports"][0]["name"]);
  EXPECT_EQ(worker["args"], (json{"--listen", "0.0.0.0:" + std::to_string(port["port"].get<int>()), "--threads", "2",
                                  "--insecure"}));

  const json& job = Object("Job", "neuroaction-coordinator");
  const std::string script = job["spec"]["template"]["spec"]["containers"][0]["args"][0];
  EXPECT_NE(script.find("dns:///neuroaction-worker:" + std::to_string(port["port"].get<int>())), std::string::npos)
      << script;
}

TEST_F(K8sManifestsTest, ProbesAskTheGrpcHealthServiceOnTheServedPort) {
  for (const json* pod : {&Object("Deployment", "neuroaction-worker")["spec"]["template"]["spec"],
                          &Object("Job", "neuroaction-coordinator")["spec"]["template"]["spec"]}) {
    for (const json& container : (*pod)["containers"]) {
      const int served = container["ports"][0]["containerPort"];
      for (const char* probe : {"readinessProbe", "livenessProbe"}) {
        EXPECT_EQ(container[probe]["grpc"]["port"], served) << container["name"] << " " << probe;
      }
      EXPECT_TRUE(container["resources"]["requests"].contains("cpu")) << container["name"];
      EXPECT_TRUE(container["resources"]["requests"].contains("memory")) << container["name"];
      EXPECT_EQ(container["image"], "localhost/neuroaction:latest") << container["name"];
    }
  }
}

TEST_F(K8sManifestsTest, TheJobReadsTheGeneratedExperimentAndWritesToTheVolume) {
  const json& config_map = Object("ConfigMap", "neuroaction-experiment");
  const json& pod = Object("Job", "neuroaction-coordinator")["spec"]["template"]["spec"];
  std::map<std::string, json> volumes;
  for (const json& volume : pod["volumes"]) volumes[volume["name"]] = volume;
  EXPECT_EQ(volumes["experiment"]["configMap"]["name"], config_map["metadata"]["name"]);
  EXPECT_EQ(volumes["runs"]["persistentVolumeClaim"]["claimName"], "neuroaction-runs");
  const json experiment = json::parse(config_map["data"]["experiment.json"].get<std::string>());
  EXPECT_EQ(experiment["algorithm"], "nsga2");
  EXPECT_EQ(experiment["evaluations"], 1000);
  const std::string script = pod["containers"][0]["args"][0];
  EXPECT_NE(script.find("--config /etc/neuroaction/experiment.json"), std::string::npos) << script;
  std::map<std::string, std::string> mounts;
  for (const json& mount : pod["containers"][0]["volumeMounts"]) mounts[mount["name"]] = mount["mountPath"];
  EXPECT_EQ(mounts["experiment"], "/etc/neuroaction");
  EXPECT_EQ(mounts["runs"], "/runs");
  EXPECT_EQ(pod["securityContext"]["fsGroup"], 10001);
}

// The TLS overlay: the same objects, every channel under mutual TLS with the
// token, the probes exec'ing neuroaction-health with the node certificate.
class K8sTlsOverlayTest : public RenderedManifests {
 protected:
  static constexpr char kTlsDir[] = "/etc/neuroaction/tls";

  void SetUp() override {
    BinaryTest::SetUp();
    Render("deploy/k8s-tls");
  }

  const json& Container(const std::string& kind, const std::string& name) {
    return Object(kind, name)["spec"]["template"]["spec"]["containers"][0];
  }

  // The probe's command as it would run here: our binary, the test's
  // certificates for the mounted Secret, `port` for the served one.
  static std::string Runnable(const json& command, const std::string& certificates, int served, int port) {
    std::vector<std::string> words = command.get<std::vector<std::string>>();
    if (!words.empty() && words[0] == "neuroaction-health") words[0] = std::string(NEUROACTION_BIN_DIR) + "/" + words[0];
    return absl::StrReplaceAll(absl::StrJoin(words, " "),
                               {{kTlsDir, certificates}, {":" + std::to_string(served), ":" + std::to_string(port)}});
  }
};

TEST_F(K8sTlsOverlayTest, RendersTheBaseObjectsWithTlsOnEveryChannelAndExecProbes) {
  std::vector<std::string> kinds;
  for (const auto& [key, object] : objects_) kinds.push_back(key.substr(0, key.find('/')));
  EXPECT_EQ(kinds, (std::vector<std::string>{"ConfigMap", "Deployment", "Job", "PersistentVolumeClaim", "Service",
                                             "Service"}));
  const std::string tls = std::string(" --tls-cert ") + kTlsDir + "/node.pem --tls-key " + kTlsDir +
                          "/node.key --tls-ca " + kTlsDir + "/ca.pem";
  const json& worker = Container("Deployment", "neuroaction-worker");
  EXPECT_EQ(absl::StrJoin(worker["args"].get<std::vector<std::string>>(), " "),
            "--listen 0.0.0.0:50051 --threads 2" + tls + " --token-file " + kTlsDir + "/token");
  const json& coordinator = Container("Job", "neuroaction-coordinator");
  EXPECT_EQ(coordinator["env"][1]["name"], "NEUROACTION_SECURITY");
  EXPECT_EQ(" " + coordinator["env"][1]["value"].get<std::string>(), tls + " --token-file " + kTlsDir + "/token");
  for (const json* container : {&worker, &coordinator}) {
    const int served = (*container)["ports"][0]["containerPort"];
    for (const char* probe : {"readinessProbe", "livenessProbe"}) {
      EXPECT_FALSE((*container)[probe].contains("grpc")) << (*container)["name"] << " " << probe;
      EXPECT_EQ(absl::StrJoin((*container)[probe]["exec"]["command"].get<std::vector<std::string>>(), " "),
                "neuroaction-health --timeout 2s" + tls + " localhost:" + std::to_string(served))
          << (*container)["name"] << " " << probe;
      EXPECT_GT((*container)[probe]["timeoutSeconds"].get<int>(), 2) << "the probe's own --timeout is 2 s";
    }
    std::map<std::string, std::string> mounts;
    for (const json& mount : (*container)["volumeMounts"]) mounts[mount["name"]] = mount["mountPath"];
    EXPECT_EQ(mounts["tls"], kTlsDir) << (*container)["name"];
  }
  for (const char* kind : {"Deployment", "Job"}) {
    const json& pod = Object(kind, "neuroaction-")["spec"]["template"]["spec"];
    std::map<std::string, json> volumes;
    for (const json& volume : pod["volumes"]) volumes[volume["name"]] = volume;
    EXPECT_EQ(volumes["tls"]["secret"]["secretName"], "neuroaction-tls") << kind;
    // Readable by the pods' user through its group only.
    EXPECT_EQ(volumes["tls"]["secret"]["defaultMode"], 0440) << kind;
    EXPECT_EQ(pod["securityContext"]["fsGroup"], 10001) << kind;
  }
}

// The rendered commands, run here with certificates made by openssl: the
// coordinator's probe passes while it waits for workers, the worker's probe
// passes over mutual TLS where a plaintext probe (the base's) cannot, and the
// run over TLS and the token gives the embedded run's result.
TEST_F(K8sTlsOverlayTest, TheRenderedCommandsAndProbesWorkTogetherOverMutualTls) {
  if (const std::string missing = neuroaction::testing::DistributedModeMissing(); !missing.empty()) GTEST_SKIP() << missing;
  std::filesystem::create_directories(Path("tls"));
  const neuroaction::testing::TestCertificates certificates(Path("tls"));
  if (!certificates.ok()) GTEST_SKIP() << certificates.error();
  const std::string bin = NEUROACTION_BIN_DIR;
  const int port = neuroaction::testing::FreePortRange(2);
  ASSERT_GT(port, 0);
  const int coordinator_port = port, worker_port = port + 1;
  const std::string certs = Path("tls");
  Write("experiment.json", neuroaction::testing::kDeploySmallRun);
  std::filesystem::create_directories(Path("runs"));

  const json& job = Container("Job", "neuroaction-coordinator");
  std::string environment;
  for (const json& variable : job["env"]) {
    environment += variable["name"].get<std::string>() + "='" +
                   absl::StrReplaceAll(variable["value"].get<std::string>(), {{kTlsDir, certs}}) + "'; ";
  }
  const std::string script = absl::StrReplaceAll(
      job["args"][0].get<std::string>(),
      {{"/etc/neuroaction/experiment.json", Path("experiment.json")},
       {"/runs", Path("runs")},
       {"dns:///neuroaction-worker:50051", "localhost:" + std::to_string(worker_port)},
       {"0.0.0.0:50050", "127.0.0.1:" + std::to_string(coordinator_port)}});
  neuroaction::testing::ChildProcess coordinator(
      {"/bin/sh", "-c", "PATH=" + bin + ":$PATH; " + environment + script}, Path("coordinator.out"),
      Path("coordinator.err"));
  const std::string coordinator_probe =
      Runnable(job["readinessProbe"]["exec"]["command"], certs, 50050, coordinator_port);
  EXPECT_TRUE(neuroaction::testing::WaitUntil([&] { return RunShell(coordinator_probe).exit_code == 0; },
                                              std::chrono::seconds(20)))
      << coordinator_probe << "\n" << coordinator.err();

  const json& deployment = Container("Deployment", "neuroaction-worker");
  std::vector<std::string> worker_argv = {bin + "/neuroaction-worker"};
  for (const std::string& arg : deployment["args"].get<std::vector<std::string>>()) {
    worker_argv.push_back(absl::StrReplaceAll(arg, {{kTlsDir, certs}, {"0.0.0.0:50051", "127.0.0.1:" + std::to_string(worker_port)}}));
  }
  neuroaction::testing::ChildProcess worker(worker_argv, Path("worker.out"), Path("worker.err"));
  for (const char* probe : {"readinessProbe", "livenessProbe"}) {
    const std::string command = Runnable(deployment[probe]["exec"]["command"], certs, 50051, worker_port);
    EXPECT_TRUE(neuroaction::testing::WaitUntil([&] { return RunShell(command).exit_code == 0; },
                                                std::chrono::seconds(20)))
        << probe << ": " << command << "\n" << worker.err();
    EXPECT_EQ(RunShell(command).out, "SERVING\n") << probe;
  }
  const neuroaction::testing::CommandResult plaintext =
      RunBinary("neuroaction-health", "--timeout 1s localhost:" + std::to_string(worker_port));
  EXPECT_EQ(plaintext.exit_code, 1) << "a plaintext probe (Kubernetes' native gRPC probe) reached a TLS worker";

  ASSERT_EQ(coordinator.Wait(std::chrono::seconds(120)), 0) << coordinator.err();
  const neuroaction::testing::CommandResult embedded = RunBinary(
      "neuroaction-coordinator", "--config " + Path("experiment.json") + " --out " + Path("embedded"));
  ASSERT_EQ(embedded.exit_code, 0) << embedded.err;
  neuroaction::testing::ExpectSameResult(Path("runs/nsga2-seed0"), Path("embedded"));
}

TEST_F(K8sManifestsTest, TheSchemaCheckRejectsBrokenObjects) {
  const std::string bad = Write("bad.yaml", R"(apiVersion: apps/v1
kind: Deployment
metadata:
  name: Bad_Name
spec:
  replicas: "3"
  selector: {matchLabels: {a: b}}
  template:
    spec:
      containers:
        - image: x
          prots: []
          readinessProbe:
            grpc: {service: x}
---
apiVersion: batch/v2
kind: Job
metadata: {name: j}
)");
  const neuroaction::testing::CommandResult checked = RunShell(kChecker + " " + bad);
  EXPECT_EQ(checked.exit_code, 1);
  EXPECT_EQ(checked.err,
            "Deployment/Bad_Name: metadata.name 'Bad_Name' is not a DNS subdomain (lower-case letters, digits, '-', '.')\n"
            "Deployment/Bad_Name: Deployment.spec.replicas: expected an integer, got str '3'\n"
            "Deployment/Bad_Name: Deployment.spec.template.spec.containers[0]: unknown field 'prots' in V1Container\n"
            "Deployment/Bad_Name: Deployment.spec.template.spec.containers[0].readinessProbe.grpc: required field "
            "'port' of V1GRPCAction is missing\n"
            "Deployment/Bad_Name: Deployment.spec.template.spec.containers[0]: required field 'name' of V1Container "
            "is missing\n"
            "Job/j: unknown apiVersion/kind batch/v2/Job\n");
}

}  // namespace
