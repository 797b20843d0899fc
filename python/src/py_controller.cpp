#include "py_controller.h"

#include <pybind11/eigen.h>

#include <stdexcept>
#include <utility>

namespace ajar::python {
namespace {

using robot::CommandMode;
using robot::ControllerContext;
using robot::ControllerTelemetry;
using robot::RobotCommand;
using robot::RobotState;
using robot::TaskHint;

class PyController final : public robot::RobotController {
 public:
  PyController(py::object controller, const ControllerContext& context,
               std::shared_ptr<FailureLog> log)
      : controller_(std::move(controller)), context_(context), log_(std::move(log)) {
    telemetry_.q_d = controller::VectorJ::Zero(context.chain.num_joints());
  }

  ~PyController() override {
    py::gil_scoped_acquire gil;
    if (py_context_) py_context_->Invalidate();
    update_ = py::object();
    estimate_name_ = py::object();
    context_object_ = py::object();
    controller_ = py::object();
  }

  void Start(const RobotState& state, const TaskHint& hint) override {
    py::gil_scoped_acquire gil;
    telemetry_.d_hat_W = hint.initial_direction_W.normalized();
    telemetry_.explore_W = telemetry_.d_hat_W;
    telemetry_.q_d = state.q;
    auto context = std::make_unique<ContextView>(&context_);
    py_context_ = context.get();
    context_object_ = py::cast(std::move(context));
    try {
      controller_.attr("start")(context_object_);
      update_ = controller_.attr("update");
    } catch (py::error_already_set& error) {
      std::string traceback;
      const std::string what = DescribePythonError(error, &traceback);
      log_->Set(traceback);
      throw std::runtime_error(what);
    }
    estimate_name_ = py::str("estimate_W");
  }

  void Update(const RobotState& state, RobotCommand* command) noexcept override {
    py::gil_scoped_acquire gil;
    try {
      const py::object result = update_(state);
      if (!py::isinstance<RobotCommand>(result))
        throw py::type_error("update() must return an ajar.Command, got " +
                             std::string(py::str(py::type::handle_of(result).attr("__name__"))));
      *command = result.cast<const RobotCommand&>();
      if (command->mode == CommandMode::kJointSetpoint) telemetry_.q_d = command->q_d_rad;
      // The controller's constraint estimate, when it keeps one (ajar.Controller.estimate_W).
      const py::object estimate = py::getattr(controller_, estimate_name_, py::none());
      if (!estimate.is_none()) telemetry_.d_hat_W = estimate.cast<Eigen::Vector3d>();
    } catch (py::error_already_set& error) {
      std::string traceback;
      failure_ = DescribePythonError(error, &traceback);
      log_->Set(traceback);
    } catch (const std::exception& error) {  // a cast that failed
      failure_ = error.what();
      log_->Set(failure_);
    }
  }

  const ControllerTelemetry& telemetry() const override { return telemetry_; }
  const char* failure() const noexcept override {
    return failure_.empty() ? nullptr : failure_.c_str();
  }

 private:
  py::object controller_;
  const ControllerContext& context_;
  std::shared_ptr<FailureLog> log_;
  ContextView* py_context_ = nullptr;  // owned by context_object_
  py::object context_object_;
  py::object update_;
  py::object estimate_name_;
  ControllerTelemetry telemetry_;
  std::string failure_;
};

}  // namespace

PyRef::PyRef(py::object object)
    : object_(new py::object(std::move(object)), [](py::object* o) {
        py::gil_scoped_acquire gil;
        delete o;
      }) {}

ContextView::ContextView(const ControllerContext* context)
    : context_(context), data_(std::make_unique<geometry::KinematicsData>(context->chain)) {}

const ControllerContext& ContextView::context() const {
  if (context_ == nullptr)
    throw std::runtime_error("this controller context belongs to an episode that has ended");
  return *context_;
}

geometry::KinematicsData& ContextView::Kinematics(const controller::VectorJ& q) {
  const ControllerContext& c = context();
  if (q.size() != c.chain.num_joints())
    throw py::value_error("expected " + std::to_string(c.chain.num_joints()) +
                          " joint positions, got " + std::to_string(q.size()));
  geometry::ForwardKinematics(c.chain, c.X_WB, q, data_.get());
  return *data_;
}

controller::Jacobian6 ContextView::Jacobian(const controller::VectorJ& q) {
  const geometry::KinematicsData& data = Kinematics(q);
  controller::Jacobian6 J;
  geometry::EndEffectorJacobian(context().chain, data, &J);
  return J;
}

std::string DescribePythonError(py::error_already_set& error, std::string* traceback) {
  std::string what;
  try {
    what = std::string(py::str(error.type().attr("__name__"))) + ": " +
           std::string(py::str(error.value()));
    const py::object format = py::module_::import("traceback").attr("format_exception");
    std::string text;
    for (const py::handle line : format(error.type(), error.value(), error.trace()))
      text += std::string(py::str(line));
    *traceback = text;
  } catch (...) {
    what = error.what();
    *traceback = what;
  }
  for (char& ch : what)  // a reason is one line
    if (ch == '\n' || ch == '\r') ch = ' ';
  return what;
}

robot::ControllerFactory PythonControllerFactory(const py::object& controller,
                                                 std::shared_ptr<FailureLog> log) {
  const py::module_ ajar = py::module_::import("ajar");
  const bool instance = py::isinstance(controller, ajar.attr("Controller"));
  if (!instance && !py::hasattr(controller, "__call__"))
    throw py::type_error("controller: expected an ajar.Controller, a subclass of it or a callable "
                         "that makes one, or a built-in law's name");
  robot::ControllerFactory factory;
  const py::object name = py::getattr(controller, "name", py::none());
  factory.name = !name.is_none() ? std::string(py::str(name))
                 : instance ? std::string(py::str(py::type::handle_of(controller).attr("__name__")))
                            : std::string(py::str(py::getattr(controller, "__name__",
                                                              py::str("python"))));
  const py::object limit = py::getattr(controller, "force_limit_N", py::none());
  if (!limit.is_none()) factory.force_limit_N = limit.cast<double>();
  const PyRef ref{controller};
  factory.make = [ref, instance, log](const ControllerContext& context)
      -> std::unique_ptr<robot::RobotController> {
    py::gil_scoped_acquire gil;
    py::object made;
    try {
      made = instance ? ref.get() : ref.get()();
      if (!py::isinstance(made, py::module_::import("ajar").attr("Controller")))
        throw py::type_error("the controller factory returned no ajar.Controller");
    } catch (py::error_already_set& error) {
      std::string traceback;
      const std::string what = DescribePythonError(error, &traceback);
      log->Set(traceback);
      throw std::runtime_error(what);
    }
    return std::make_unique<PyController>(std::move(made), context, log);
  };
  return factory;
}

}  // namespace ajar::python
