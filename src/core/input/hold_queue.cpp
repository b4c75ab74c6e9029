#include "reset_uio/core/input/hold_queue.h"

namespace reset_uio {

const char* toString(ReleaseReason reason) {
  switch (reason) {
    case ReleaseReason::kReady: return "ready";
    case ReleaseReason::kTimeout: return "timeout";
    case ReleaseReason::kQueueFull: return "queue_full";
    case ReleaseReason::kFlushed: return "flushed";
  }
  return "unknown";
}

}  // namespace reset_uio
