// Tells ThreadSanitizer what gRPC guarantees about an asynchronous call: what
// the thread starting it wrote before the start happens before its
// completion callback runs on a gRPC thread. gRPC's core (Debian's libgrpc,
// built without -fsanitize=thread) hands the call over through locks TSan
// cannot see, so without this the callback's reads of the request, or of the
// state it captured, look like races. No-ops outside TSan builds.
#pragma once

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace neuroaction::service {

// Call right before starting the call, with an address that identifies it
// (its context or request) and stays valid until the callback ran.
inline void CallStarting([[maybe_unused]] const void* call) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(const_cast<void*>(call));
#endif
}

// Call first thing in the call's completion callback, with the same address.
inline void CallbackRunning([[maybe_unused]] const void* call) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(const_cast<void*>(call));
#endif
}

}  // namespace neuroaction::service
