// The Kubernetes manifests in deploy/k8s, rendered by `kubectl kustomize` as a
// user's `kubectl apply -k deploy/k8s` would, checked against the API schema
// (tests/deploy/k8s_schema_check.py) and for the wiring between the objects.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binary_test.h"

namespace {

using nlohmann::json;

const std::string kSource = NEUROACTION_SOURCE_DIR;
const std::string kChecker = "/usr/bin/python3 " + kSource + "/tests/deploy/k8s_schema_check.py";

class K8sManifestsTest : public neuroaction::testing::BinaryTest {
 protected:
  void SetUp() override {
    BinaryTest::SetUp();
    if (RunShell("command -v kubectl").exit_code != 0) {
      GTEST_SKIP() << "kubectl is not installed (deploy/install-deps.sh installs Debian's kubernetes-client)";
    }
    if (RunShell("/usr/bin/python3 -c 'import kubernetes, yaml'").exit_code != 0) {
      GTEST_SKIP() << "the schema check needs /usr/bin/python3 with python3-kubernetes (deploy/install-deps.sh)";
    }
    const neuroaction::testing::CommandResult built =
        RunShell("kubectl kustomize " + kSource + "/deploy/k8s > " + Path("rendered.yaml"));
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
