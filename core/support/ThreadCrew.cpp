#include "core/support/ThreadCrew.hpp"

namespace asmplan {

ThreadCrew::ThreadCrew(unsigned members) {
  try {
    for (unsigned m = 1; m < members; ++m) helpers_.emplace_back([this, m] { serve(m); });
  } catch (...) {  // a thread that could not start: those that did are stopped
    close();
    throw;
  }
}

ThreadCrew::~ThreadCrew() { close(); }

void ThreadCrew::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  start_.notify_all();
  for (auto& t : helpers_) t.join();
  helpers_.clear();
}

void ThreadCrew::run(const std::function<void(unsigned)>& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    running_ = static_cast<unsigned>(helpers_.size());
    error_ = nullptr;
    ++round_;
  }
  start_.notify_all();
  std::exception_ptr mine;
  try {
    job(0);
  } catch (...) {
    mine = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
  job_ = nullptr;
  if (!mine) mine = error_;
  if (mine) std::rethrow_exception(mine);
}

void ThreadCrew::serve(unsigned member) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return closing_ || round_ != seen; });
      if (closing_) return;
      seen = round_;
      job = job_;
    }
    std::exception_ptr error;
    try {
      (*job)(member);
    } catch (...) {
      error = std::current_exception();
    }
    finish(error);
  }
}

void ThreadCrew::finish(std::exception_ptr error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error && !error_) error_ = error;
    --running_;
  }
  done_.notify_one();
}

}  // namespace asmplan
