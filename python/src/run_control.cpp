// Long calls release the GIL and stay interruptible: the work runs on a
// helper thread, the calling thread polls Python's signal handlers.
//
// Python runs signal handlers only in the main thread, between bytecodes; a
// thread blocked in C++ never sees Ctrl-C. So the caller waits in short
// slices with the GIL released and calls PyErr_CheckSignals between them.
// A raised handler (KeyboardInterrupt by default) sets the library's stop
// flag: the samples under way finish and the finished prefix is returned,
// as the CLI does on SIGINT. Further signals while those samples finish
// are absorbed (a sample takes milliseconds); the caller then raises.
#include "bindings.h"

#include <chrono>
#include <exception>
#include <future>
#include <thread>

namespace randcuts::python {

namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(20);

py::object fetch_pending_error() {
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
  PyErr_Fetch(&type, &value, &traceback);
  PyErr_NormalizeException(&type, &value, &traceback);
  if (traceback && value) PyException_SetTraceback(value, traceback);
  Py_XDECREF(type);
  Py_XDECREF(traceback);
  return value ? py::reinterpret_steal<py::object>(value) : py::object(py::none());
}

}  // namespace

py::object run_interruptible(const std::function<void(const std::atomic<bool>* stop)>& work,
                             const std::atomic<long long>* counter, const py::object& progress,
                             const py::object& total) {
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::promise<void> finished_promise;
  std::future<void> finished = finished_promise.get_future();
  std::thread helper([&] {
    try {
      work(&stop);
    } catch (...) {
      error = std::current_exception();
    }
    finished_promise.set_value();
  });

  py::object pending = py::none();
  long long reported = -1;
  for (;;) {
    bool done = false;
    {
      py::gil_scoped_release release;
      done = finished.wait_for(kPollInterval) == std::future_status::ready;
    }
    if (PyErr_CheckSignals() != 0) {
      py::object e = fetch_pending_error();
      if (pending.is_none()) pending = e;
      stop = true;
    }
    if (counter && !progress.is_none() && pending.is_none()) {
      const long long n = counter->load(std::memory_order_relaxed);
      if (n != reported || done) {
        reported = n;
        try {
          progress(n, total);
        } catch (py::error_already_set& e) {
          e.restore();
          pending = fetch_pending_error();
          stop = true;
        }
      }
    }
    if (done) break;
  }
  {
    py::gil_scoped_release release;
    helper.join();
  }
  if (error) std::rethrow_exception(error);
  return pending;
}

}  // namespace randcuts::python
