// runForkPool (fork_pool.h): every record of every task reaches the caller once, in the
// calling thread, whatever the number of processes and however large the records (more
// than a pipe buffer); a worker that dies or throws loses only its own records; the
// caller's own exception comes out after the workers are reaped; bad jobs are refused.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <stdexcept>
#include <thread>

#include "reset_uio/core/common/errors.h"
#include "core/common/fork_pool.h"

namespace reset_uio {
namespace {

constexpr size_t kLength = 6000;  // 48 kB per record: several records overflow a 64 kB pipe

// Record k of task c: [c, k, then c * 1000 + k + i / 7 for i = 2..].
Record makeRecord(size_t c, size_t k) {
  Record r(kLength);
  r[0] = static_cast<double>(c);
  r[1] = static_cast<double>(k);
  for (size_t i = 2; i < kLength; ++i) r[i] = static_cast<double>(c * 1000 + k) + i / 7.0;
  return r;
}

struct Collected {
  std::map<std::pair<size_t, size_t>, int> count;  // (task, k) -> times received
  bool payload_ok = true, thread_ok = true;
};

ForkPoolJob job(size_t tasks, int jobs, Collected& got, std::function<void(size_t)> before = {}) {
  const std::thread::id caller = std::this_thread::get_id();
  ForkPoolJob j;
  j.tasks = tasks;
  j.jobs = jobs;
  j.record_length = kLength;
  j.run = [before](size_t c, const EmitRecord& emit) {
    for (size_t k = 0; k < 3; ++k) {
      if (before) before(c);
      emit(makeRecord(c, k));
    }
  };
  j.receive = [&got, caller](const Record& r) {
    const size_t c = static_cast<size_t>(r[0]), k = static_cast<size_t>(r[1]);
    ++got.count[{c, k}];
    got.payload_ok = got.payload_ok && r == makeRecord(c, k);
    got.thread_ok = got.thread_ok && std::this_thread::get_id() == caller;
  };
  return j;
}

bool noChildLeft() {
  errno = 0;
  return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

TEST(ForkPool, EveryRecordArrivesOnceForAnyNumberOfProcesses) {
  for (int jobs : {1, 2, 3, 8}) {
    Collected got;
    runForkPool(job(25, jobs, got));
    EXPECT_EQ(got.count.size(), 75u) << "jobs " << jobs;
    for (const auto& [key, times] : got.count) EXPECT_EQ(times, 1) << key.first << "/" << key.second;
    EXPECT_TRUE(got.payload_ok) << "jobs " << jobs;
    EXPECT_TRUE(got.thread_ok) << "jobs " << jobs;
    EXPECT_TRUE(noChildLeft());
  }
}

TEST(ForkPool, MoreProcessesThanTasks) {
  Collected got;
  runForkPool(job(2, 8, got));
  EXPECT_EQ(got.count.size(), 6u);
  EXPECT_TRUE(noChildLeft());
}

TEST(ForkPool, ADeadWorkerLosesOnlyItsOwnRecords) {
  const pid_t parent = ::getpid();
  Collected got;
  // jobs = 2: the worker runs the odd tasks and dies at its first record of task 3.
  runForkPool(job(8, 2, got, [parent](size_t c) {
    if (::getpid() != parent && c == 3) ::_exit(7);
  }));
  for (size_t c = 0; c < 8; ++c)
    for (size_t k = 0; k < 3; ++k) {
      const bool expected = c % 2 == 0 || c == 1;  // task 1 finished before the death
      EXPECT_EQ(got.count.count({c, k}), expected ? 1u : 0u) << c << "/" << k;
    }
  EXPECT_TRUE(got.payload_ok);
  EXPECT_TRUE(noChildLeft());
}

TEST(ForkPool, AThrowingWorkerLosesOnlyItsOwnRecords) {
  const pid_t parent = ::getpid();
  Collected got;
  runForkPool(job(6, 3, got, [parent](size_t c) {
    if (::getpid() != parent && c == 1) throw std::runtime_error("worker trouble");
  }));
  // Worker 1 runs tasks 1 and 4 and stops at task 1; worker 2 (tasks 2, 5) and the caller
  // (0, 3) deliver everything.
  EXPECT_EQ(got.count.size(), 12u);
  EXPECT_EQ(got.count.count({1, 0}), 0u);
  EXPECT_EQ(got.count.count({4, 0}), 0u);
  EXPECT_EQ(got.count.count({5, 2}), 1u);
  EXPECT_TRUE(noChildLeft());
}

TEST(ForkPool, TheCallersExceptionComesOutAfterTheWorkersAreReaped) {
  const pid_t parent = ::getpid();
  Collected got;
  EXPECT_THROW(runForkPool(job(4, 2, got, [parent](size_t c) {
                 if (::getpid() == parent && c == 2) throw std::runtime_error("caller trouble");
               })),
               std::runtime_error);
  EXPECT_EQ(got.count.count({1, 2}), 1u);  // the worker's records were still collected
  EXPECT_EQ(got.count.count({3, 2}), 1u);
  EXPECT_TRUE(noChildLeft());
}

TEST(ForkPool, BadJobsAreRefused) {
  Collected got;
  ForkPoolJob j = job(3, 0, got);
  EXPECT_THROW(runForkPool(j), Error);
  j = job(3, 1, got);
  j.record_length = 0;
  EXPECT_THROW(runForkPool(j), Error);
  j = job(3, 1, got);
  j.record_length = 5;  // the task emits kLength values
  try {
    runForkPool(j);
    ADD_FAILURE() << "a record of the wrong length was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "record");
    EXPECT_EQ(e.kind(), ErrorKind::kSize);
  }
  EXPECT_TRUE(noChildLeft());
}

}  // namespace
}  // namespace reset_uio
