// A long computation that Ctrl-C stops from Python: `work(stop)` runs on a
// thread of its own with the GIL released, and watches `stop` (through a
// Deadline's orWhen, say); meanwhile the calling thread takes the GIL every
// 50 ms to hear a signal (PyErr_CheckSignals). On Ctrl-C it sets `stop`,
// waits for the work to end, and raises KeyboardInterrupt. The work's own
// exceptions reach the caller as they are.
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <optional>
#include <thread>

#include <pybind11/pybind11.h>

namespace asmplan::python {

template <typename Work>
auto interruptible(Work&& work) {
  std::atomic<bool> stop{false};
  auto task = std::async(std::launch::async, [&] { return work(static_cast<const std::atomic<bool>&>(stop)); });
  std::optional<pybind11::error_already_set> raised;
  for (;;) {
    std::future_status ready;
    {
      pybind11::gil_scoped_release released;
      ready = task.wait_for(std::chrono::milliseconds(50));
    }
    if (ready == std::future_status::ready) break;
    if (!raised && PyErr_CheckSignals() != 0) {
      raised.emplace();  // takes the pending KeyboardInterrupt
      stop = true;
    }
  }
  if (raised) {
    try {
      task.get();
    } catch (...) {  // stopped: what it says is beside the point
    }
    throw std::move(*raised);
  }
  return task.get();
}

}  // namespace asmplan::python
