// What every function of the Python module shares: keyword arguments as a request, the
// library's errors as Python exceptions, long runs off the interpreter's lock with Ctrl-C
// honoured, and the docstrings written from the declarations.
#pragma once

#include <api/requests.h>
#include <holdfast/errors.h>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace holdfast::python {

// Keyword arguments as the request the CLI's flags make: the key with '-' for '_'
// (max_visited -> "max-visited"), the value as typed on the command line: True/False ->
// "true"/"false", numbers as Python prints them (repr: every digit), lists and 1-D arrays as
// "1,2,3", paths as text. None means not given. The library parses and checks the texts.
api::Request request_of(const pybind11::dict& settings);

// request_of() once per distinct set of keyword and value objects, the values immutable (None,
// float, int, bool, str): the same call made again shares the request made the first time.
// Needs the GIL; the request stays valid without it.
std::shared_ptr<const api::Request> cached_request_of(const pybind11::dict& settings);
// The same of a vectorcall's keywords: their names (a tuple, or nullptr for none) and values.
std::shared_ptr<const api::Request> cached_request_of(PyObject* names, PyObject* const* values);

// The OSError subclass for a file that cannot be read (missing, a folder, no permission);
// OSError itself when it can be read after all.
PyObject* unreadable_file_error(const std::string& file);
// Raises the InputError as Python does for the same trouble: OSError (FileNotFoundError,
// IsADirectoryError, PermissionError) for a file that cannot be opened (unopened_file()), else
// ValueError; the message is the CLI's line without its "holdfast: ".
[[noreturn]] void raise_input_error(const InputError& error);

template <typename Work>
void with_input_errors(Work&& work) {
  try {
    work();
  } catch (const InputError& error) {
    raise_input_error(error);
  }
}

// A long run (a search, a batch, a sweep): on its own thread, without the GIL, while the calling
// thread checks for signals every 20 ms (Python runs signal handlers on the main thread only,
// so the check cannot be made from the run's threads). Ctrl-C, or an exception raised by a
// Python callback, sets the cancel flag the library polls; the run returns what it has, and
// raise_pending() raises the exception then.
class Watch {
 public:
  Watch() = default;
  Watch(const Watch&) = delete;
  Watch& operator=(const Watch&) = delete;
  ~Watch();

  const std::atomic<bool>* cancel_flag() const { return &cancel_; }
  bool failed() const { return failed_.load(); }

  // With the GIL held and a Python error set: keeps the error (the first only) and cancels.
  void fail_with_current_error();

  // Runs `work` as described above; called with the GIL held. Rethrows what `work` throws.
  void run(const std::function<void()>& work);

  // Raises the kept error, if any, with `result` (the run's result so far) as its attribute
  // `result`; called with the GIL held.
  void raise_pending(pybind11::handle result);

 private:
  std::atomic<bool> cancel_{false};
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  PyObject* type_ = nullptr;
  PyObject* value_ = nullptr;
  PyObject* traceback_ = nullptr;
};

// The docstrings, from api::solvers() (the declarations of every setting).
struct Docs {
  std::string module, progress, model, model_init, info, load_model, evaluate, evaluate_contacts, check, search,
      evaluate_many, solvers, sweep, read_runs;
};
Docs make_docs(const nlohmann::json& solvers);

}  // namespace holdfast::python
