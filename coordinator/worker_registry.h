// What worker discovery (coordinator/worker_discovery.h) and the
// coordinator's gRPC service need from whoever farms out the work: workers
// appear and disappear by address, registered ones keep their place by
// heartbeats. Thread-safe in every implementation.
#pragma once

#include <string>

#include "coordinator/worker_pool.h"

namespace neuroaction::coordinator {

class WorkerRegistry {
 public:
  virtual ~WorkerRegistry() = default;

  // `origin` names a worker at `address` (host:port); a known address is
  // not added twice.
  virtual void AddWorker(const std::string& address, WorkerOrigin origin) = 0;
  // `origin` no longer names it; once nothing does, it is dropped for
  // `reason` and its batches go to the others.
  virtual void RemoveWorker(const std::string& address, WorkerOrigin origin, const std::string& reason) = 0;
  // A registered worker's heartbeat; false when it is not (or no longer)
  // registered and should register again.
  virtual bool Heartbeat(const std::string& address) = 0;
  // How often registered workers must send a heartbeat.
  virtual double heartbeat_interval_seconds() const = 0;
};

}  // namespace neuroaction::coordinator
