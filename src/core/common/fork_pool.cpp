#include "core/common/fork_pool.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {

struct Worker {
  pid_t pid = -1;
  int fd = -1;                // read end; -1 once the worker closed its pipe
  std::vector<char> buffer;   // bytes of a record not yet complete
};

bool writeAll(int fd, const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t w = ::write(fd, p, bytes);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    bytes -= static_cast<size_t>(w);
  }
  return true;
}

// In the child: run tasks w, w + jobs, ... and stream their records; never returns.
[[noreturn]] void runWorker(const ForkPoolJob& job, size_t w, int fd) {
  bool ok = true;
  try {
    for (size_t c = w; c < job.tasks && ok; c += static_cast<size_t>(job.jobs))
      job.run(c, [&](const Record& record) {
        ok = ok && record.size() == job.record_length &&
             writeAll(fd, record.data(), record.size() * sizeof(double));
      });
  } catch (...) {
    ok = false;
  }
  ::close(fd);
  ::_exit(ok ? 0 : 1);  // no destructors, no atexit handlers of the parent's state
}

std::vector<Worker> forkWorkers(const ForkPoolJob& job) {
  std::vector<Worker> workers;
  for (int w = 1; w < job.jobs; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) break;  // fewer workers: the caller solves what is missing
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      break;
    }
    if (pid == 0) {
      ::close(fds[0]);
      for (const Worker& other : workers) ::close(other.fd);
      runWorker(job, static_cast<size_t>(w), fds[1]);
    }
    ::close(fds[1]);
    workers.push_back({pid, fds[0], {}});
  }
  return workers;
}

// Reads what poll() says is ready and hands every complete record to job.receive.
void drain(const ForkPoolJob& job, std::vector<Worker>& workers, bool block) {
  std::vector<pollfd> fds;
  std::vector<Worker*> owners;
  for (Worker& wk : workers)
    if (wk.fd >= 0) {
      fds.push_back({wk.fd, POLLIN, 0});
      owners.push_back(&wk);
    }
  if (fds.empty()) return;
  if (::poll(fds.data(), fds.size(), block ? -1 : 0) <= 0) return;
  const size_t record_bytes = job.record_length * sizeof(double);
  Record record(job.record_length);
  for (size_t f = 0; f < fds.size(); ++f) {
    if (fds[f].revents == 0) continue;
    Worker& wk = *owners[f];
    char chunk[65536];
    const ssize_t got = ::read(wk.fd, chunk, sizeof(chunk));
    if (got < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (got <= 0) {  // end of stream (or a broken pipe): the worker is done
      ::close(wk.fd);
      wk.fd = -1;
      continue;
    }
    wk.buffer.insert(wk.buffer.end(), chunk, chunk + got);
    size_t used = 0;
    for (; wk.buffer.size() - used >= record_bytes; used += record_bytes) {
      std::memcpy(record.data(), wk.buffer.data() + used, record_bytes);
      job.receive(record);
    }
    wk.buffer.erase(wk.buffer.begin(), wk.buffer.begin() + static_cast<long>(used));
  }
}

bool anyOpen(const std::vector<Worker>& workers) {
  return std::any_of(workers.begin(), workers.end(), [](const Worker& w) { return w.fd >= 0; });
}

}  // namespace

void runForkPool(const ForkPoolJob& job) {
  if (job.jobs < 1) throw Error(ErrorKind::kConfig, "jobs", "must be >= 1");
  if (job.record_length < 1) throw Error(ErrorKind::kConfig, "record_length", "must be >= 1");
  const int jobs = static_cast<int>(std::min<size_t>(static_cast<size_t>(job.jobs), job.tasks));
  ForkPoolJob local = job;
  local.jobs = std::max(jobs, 1);
  std::vector<Worker> workers = forkWorkers(local);
  std::exception_ptr error;  // the caller's own share failed: still collect and reap the workers
  try {
    for (size_t c = 0; c < local.tasks; c += static_cast<size_t>(local.jobs))
      local.run(c, [&](const Record& record) {
        if (record.size() != local.record_length)
          throw Error(ErrorKind::kSize, "record", "has " + std::to_string(record.size()) +
                                                      " values, expected " + std::to_string(local.record_length));
        local.receive(record);
        if (!workers.empty()) drain(local, workers, false);
      });
  } catch (...) {
    error = std::current_exception();
  }
  while (anyOpen(workers)) drain(local, workers, true);
  for (const Worker& wk : workers) {
    int status = 0;
    while (::waitpid(wk.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace reset_uio
