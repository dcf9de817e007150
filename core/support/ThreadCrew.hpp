// A fixed set of threads that run one job together, round after round: the
// calling thread and its helpers each run the job with their own member
// number, and run() returns when all of them have. For loops that hand out
// many short parallel phases (the graph builder's levels), where starting
// threads for each phase would cost more than the phase.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace asmplan {

class ThreadCrew {
 public:
  // `members` threads in all, the caller included (at least one).
  explicit ThreadCrew(unsigned members);
  ~ThreadCrew();
  ThreadCrew(const ThreadCrew&) = delete;
  ThreadCrew& operator=(const ThreadCrew&) = delete;

  unsigned members() const { return static_cast<unsigned>(helpers_.size()) + 1; }

  // job(m) for every member m (0: the calling thread), at once; returns when
  // all have returned, rethrowing an exception one of them threw (the
  // caller's own, else the first of a helper's).
  void run(const std::function<void(unsigned)>& job);

 private:
  void serve(unsigned member);
  void close();  // stops and joins the helpers
  void finish(std::exception_ptr error);

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  std::uint64_t round_ = 0;   // counts the jobs handed out
  unsigned running_ = 0;      // helpers still in the current job
  bool closing_ = false;
  std::exception_ptr error_;  // the current job's first
};

}  // namespace asmplan
