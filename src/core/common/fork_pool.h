#pragma once
// Independent tasks split over forked worker processes, their results streamed back to the
// caller as fixed-length records of doubles over one pipe per worker.
// Why processes and not threads: the LMI grid (lmi_design.h) solves its SDPs with CSDP,
// which keeps static state (op_o()'s `static double **work`, see sdp.h), so two solves can
// never run at the same time in one process; separate address spaces make them independent.
// It is the core's one parallel mechanism: the Monte Carlo's trials (monte_carlo.h) run on
// it too (independent, a few numbers each, so a second, threaded pool would only add a
// second way to fail); nothing in the core shares memory between workers.
// Task c runs in process c mod jobs: workers 1..jobs-1 are forked, the caller is process 0
// and runs its own share in between draining the pipes. Every record, the caller's own
// included, reaches `receive` in the calling thread, in arrival order. A worker that dies or
// cannot be started loses its records: the caller sees which ones are missing (its records
// carry their own key) and solves those itself.
#include <cstddef>
#include <functional>
#include <vector>

namespace reset_uio {

using Record = std::vector<double>;
using EmitRecord = std::function<void(const Record& record)>;

struct ForkPoolJob {
  size_t tasks = 0;
  int jobs = 1;                 // processes in all, the caller included; 1 = no fork
  size_t record_length = 0;     // doubles per record; every emitted record has this length
  // Runs task c; may emit any number of records. An exception (or a record of the wrong
  // length) in a worker ends that worker: its records so far are kept, the rest are
  // missing. In the caller it is rethrown once every worker has been reaped.
  std::function<void(size_t task, const EmitRecord& emit)> run;
  std::function<void(const Record& record)> receive;  // in the calling thread only
};

// Returns once every worker has finished and been reaped.
void runForkPool(const ForkPoolJob& job);

}  // namespace reset_uio
