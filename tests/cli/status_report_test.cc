// neuroaction-status's two outputs for one RunStatus: the JSON contract
// (README.md, "Status JSON") and the table.
#include "tools/neuroaction-status/status_report.h"

#include <string>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace neuroaction::status {
namespace {

v1::RunStatus Example() {
  v1::RunStatus status;
  status.set_run_id("nsga2-seed3");
  status.set_state("running");
  status.set_algorithm("nsga2");
  status.set_generation(7);
  status.set_generations(20);
  status.set_evaluations(350);
  status.set_evaluations_budget(1000);
  status.set_hypervolume(412.5);
  status.set_front_size(9);
  status.set_eta_seconds(125.0);
  status.set_checkpoint_generation(6);
  v1::WorkerStatus* worker = status.add_workers();
  worker->set_address("10.0.0.7:50051");
  worker->set_state("busy");
  worker->set_threads(4);
  worker->set_in_flight(12);
  worker->set_completed(300);
  worker->set_failed(1);
  worker->set_evaluations_per_s(48.25);
  v1::WorkerStatus* dropped = status.add_workers();
  dropped->set_address("10.0.0.8:50051");
  dropped->set_state("dropped");
  return status;
}

TEST(StatusReportTest, JsonHasExactlyTheDocumentedFieldsInOrder) {
  const nlohmann::ordered_json json = StatusJson(Example());
  EXPECT_EQ(json.dump(),
            R"({"run_id":"nsga2-seed3","state":"running","algorithm":"nsga2","generation":7,"generations":20,)"
            R"("evaluations":350,"evaluations_budget":1000,"hypervolume":412.5,"front_size":9,"eta_seconds":125.0,)"
            R"("checkpoint_generation":6,"workers":[)"
            R"({"address":"10.0.0.7:50051","state":"busy","threads":4,"in_flight":12,"completed":300,"failed":1,)"
            R"("evaluations_per_s":48.25},)"
            R"({"address":"10.0.0.8:50051","state":"dropped","threads":0,"in_flight":0,"completed":0,"failed":0,)"
            R"("evaluations_per_s":0.0}]})");
}

TEST(StatusReportTest, JsonWithoutWorkersHasAnEmptyList) {
  v1::RunStatus status = Example();
  status.clear_workers();
  status.set_error("not in the JSON: the table shows it");
  const nlohmann::ordered_json json = StatusJson(status);
  EXPECT_TRUE(json["workers"].is_array());
  EXPECT_TRUE(json["workers"].empty());
  EXPECT_FALSE(json.contains("error"));
}

TEST(StatusReportTest, TableShowsTheRunAndOneRowPerWorker) {
  v1::RunStatus status = Example();
  status.set_state("failed");
  status.set_error("no worker answered for 60 s");
  const std::string table = StatusTable(status);
  EXPECT_EQ(table,
            "run         nsga2-seed3 (nsga2)\n"
            "state       failed\n"
            "error       no worker answered for 60 s\n"
            "generation  7 of 20 (checkpoint: 6)\n"
            "evaluations 350 of 1000\n"
            "front       9 policies, hypervolume 412.5\n"
            "eta         2 min 05 s\n"
            "\n"
            "address         state      threads in_flight  completed  failed  evals/s\n"
            "10.0.0.7:50051  busy             4        12        300       1     48.2\n"
            "10.0.0.8:50051  dropped          0         0          0       0      0.0\n");
}

}  // namespace
}  // namespace neuroaction::status
