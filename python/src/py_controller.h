#pragma once
// A controller written in Python (a subclass of ajar.Controller: start(context), update(state) ->
// Command) run by the C++ episode: PyController is the robot::RobotController that calls it,
// taking the interpreter's lock for each call (the episode runs with the lock released, so
// `ajar.bench`'s threads and other Python threads go on meanwhile).
//
// An exception raised in update() cannot cross the controller contract (Update() is noexcept): it
// is caught, its "Type: message" becomes failure() (the episode then ends `controller-error:
// <Type: message>`) and its formatted traceback goes to the run's FailureLog. One raised in
// start() is thrown on as a std::runtime_error with the same text: the episode ends
// `controller-error: Start() threw: <Type: message>`.
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <string>

#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_context.h"
#include "ajar/robot/robot_controller.h"

namespace ajar::python {

namespace py = pybind11;

/// A Python object that may be copied and destroyed on threads that do not hold the interpreter's
/// lock (a ControllerFactory is copied into every episode and suite): the shared_ptr's count is
/// thread-safe, and the last owner takes the lock to drop the reference.
class PyRef {
 public:
  PyRef() = default;
  explicit PyRef(py::object object);
  const py::object& get() const { return *object_; }
  explicit operator bool() const { return object_ != nullptr; }

 private:
  std::shared_ptr<py::object> object_;
};

/// Where the Python controllers of one run (an episode, a sweep) leave their tracebacks: the last
/// one is kept.
struct FailureLog {
  std::mutex mutex;
  std::string traceback;  ///< empty: no Python controller raised
  void Set(std::string text) {
    std::lock_guard<std::mutex> lock(mutex);
    traceback = std::move(text);
  }
  std::string Get() {
    std::lock_guard<std::mutex> lock(mutex);
    return traceback;
  }
};

/// What a Python controller's start(context) gets: the robot's ControllerContext, its kinematics
/// as functions. It refers to the episode's context, so it is usable only while the episode runs
/// (a kept context raises RuntimeError afterwards).
class ContextView {
 public:
  explicit ContextView(const robot::ControllerContext* context);
  void Invalidate() { context_ = nullptr; }
  const robot::ControllerContext& context() const;
  /// Forward kinematics at q: the hand pose X_WE (4 x 4) and fills the workspace for jacobian.
  geometry::KinematicsData& Kinematics(const controller::VectorJ& q);
  controller::Jacobian6 Jacobian(const controller::VectorJ& q);

 private:
  const robot::ControllerContext* context_;
  std::unique_ptr<geometry::KinematicsData> data_;
};

/// "Type: message" of the Python exception `error`, and (into *traceback) its formatted traceback.
std::string DescribePythonError(py::error_already_set& error, std::string* traceback);

/// The factory of a Python controller: `controller` is an ajar.Controller instance (used as it
/// is: one episode) or a callable making one (a class: a fresh one per episode, as `ajar.bench`
/// needs). Its name is the controller's `name` attribute (else its class name), its force limit
/// its `force_limit_N` (None: it states none). Call with the interpreter's lock held.
robot::ControllerFactory PythonControllerFactory(const py::object& controller,
                                                 std::shared_ptr<FailureLog> log);

}  // namespace ajar::python
