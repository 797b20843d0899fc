// ajar._ajar: the C++ side of the Python package (python/ajar/__init__.py is the user's side). It
// wraps the same pieces the `ajar` program uses: the world and parameter readers (sim/config),
// random mechanisms (sim/scenario), the episode (sim/episode), `ajar run --json`'s object
// (bench/result_json.h), the trace writer, the suite runner and the summary (bench/). The
// interpreter's lock is released while C++ works.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/controller/config_error.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/robot/controller_plugin.h"
#include "ajar/robot/robot_model.h"
#include "ajar/scenario/random_mechanism.h"
#include "ajar/scenario/random_mechanism_ranges.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/trace_writer.h"
#include "py_controller.h"
#include "result_json.h"
#include "suite.h"
#include "suite_runner.h"
#include "sweep_output.h"
#include "summary.h"

namespace ajar::python {
namespace {

using config::WorldSpec;
using controller::VectorJ;
using robot::CommandMode;
using robot::RobotCommand;
using robot::RobotState;

PyObject* config_error_type = nullptr;

// A loaded world: shared, never changed after loading (episodes copy what they change).
struct World {
  std::shared_ptr<const WorldSpec> spec;
};

// A mechanism to run: an index into the world it runs in (a world's own, or a random
// mechanism's world, scenario::RandomMechanismWorld, with it as index 0).
struct Mechanism {
  std::shared_ptr<const WorldSpec> world;
  int index = 0;
  std::optional<std::uint64_t> random_seed;
  std::string kind;     // a random mechanism's
  std::string variant;  // a random mechanism's
  const config::MechanismSpec& spec() const { return world->mechanisms.at(index); }
};

// A parameter file and overrides by dotted path (a suite grid's, `ajar run --set`'s), applied to
// a world by bench::ParamsWithOverrides when an episode runs.
struct Params {
  std::string path;
  std::vector<bench::ParamOverride> overrides;
};

VectorJ ToVectorJ(const Eigen::VectorXd& v, const char* what) {
  if (v.size() > VectorJ::MaxRowsAtCompileTime)
    throw py::value_error(std::string(what) + ": at most 7 joints, got " +
                          std::to_string(v.size()));
  return VectorJ(v);
}

Eigen::Matrix4d Matrix(const Eigen::Isometry3d& X) { return X.matrix(); }

// The world an episode runs in, with `params` (a Params, a dict of overrides, a path, or None)
// and `faults` (a file with a `faults:` section, or None) applied, as `ajar run` applies --params,
// --set and --faults.
WorldSpec EpisodeWorldSpec(const Mechanism& mechanism, const py::object& params,
                           const py::object& faults) {
  WorldSpec world = *mechanism.world;
  std::vector<bench::ParamOverride> overrides;
  if (py::isinstance<Params>(params)) {
    const Params& p = params.cast<const Params&>();
    world.params_path = p.path;
    world.params = config::LoadParamsFile(p.path, world.time_step_s);
    overrides = p.overrides;
  } else if (py::isinstance<py::str>(params)) {
    world.params_path = params.cast<std::string>();
    world.params = config::LoadParamsFile(world.params_path, world.time_step_s);
  } else if (py::isinstance<py::dict>(params)) {
    const py::object pairs = py::module_::import("ajar").attr("_override_list")(params);
    for (const auto& [path, value] : pairs.cast<std::vector<std::pair<std::string, std::string>>>())
      overrides.push_back({path, value});
  } else if (!params.is_none()) {
    throw py::type_error("params: expected ajar.load_params(...), a dict of overrides by dotted "
                         "path, a parameter file's path or None");
  }
  if (!overrides.empty()) world.params = bench::ParamsWithOverrides(world, overrides);
  if (!faults.is_none()) world.params.faults = config::LoadFaultsFile(faults.cast<std::string>());
  return world;
}

Mechanism FindMechanism(const World& world, const py::object& mechanism) {
  if (py::isinstance<Mechanism>(mechanism)) return mechanism.cast<Mechanism>();
  if (!py::isinstance<py::str>(mechanism))
    throw py::type_error("mechanism: expected a name, a world's Mechanism or "
                         "ajar.random_mechanism(...)");
  const std::string name = mechanism.cast<std::string>();
  const std::optional<int> index = world.spec->FindMechanism(name);
  if (!index) {
    std::string names;
    for (const config::MechanismSpec& m : world.spec->mechanisms)
      names += (names.empty() ? "" : ", ") + m.name;
    throw py::key_error("no mechanism '" + name + "' in " + world.spec->path + " (it has " +
                        names + ")");
  }
  return Mechanism{world.spec, *index, std::nullopt, "", ""};
}

// The options of an episode, as `ajar run` makes them (--controller, --controller-plugin, --seed,
// --start). `controller`: None (the robot's own law), a built-in law's name, or a Python
// controller (PythonControllerFactory).
sim::EpisodeOptions MakeOptions(const WorldSpec& world, const py::object& controller,
                                const std::string& start, std::uint64_t seed,
                                const std::string& plugin, const std::shared_ptr<FailureLog>& log) {
  sim::EpisodeOptions options;
  const std::optional<sim::EpisodeStart> where = sim::EpisodeStartFromString(start);
  if (!where) throw py::value_error("start: expected 'home' or 'grasped', got '" + start + "'");
  options.start = *where;
  options.seed = seed;
  if (!plugin.empty()) {
    if (!controller.is_none())
      throw py::value_error("controller and controller_plugin: give one of them");
    std::string load_error;
    options.custom_controller = robot::LoadControllerPluginOrFailing(plugin, &load_error);
  } else if (py::isinstance<py::str>(controller)) {
    const std::string name = controller.cast<std::string>();
    const std::optional<robot::ControllerKind> kind = robot::ControllerKindFromString(name);
    if (!kind)
      throw py::value_error("controller: expected 'joint', 'follow', 'cartesian', an "
                            "ajar.Controller or None, got '" + name + "'");
    const std::string mismatch = sim::ControllerMismatch(world, *kind);
    if (!mismatch.empty()) throw py::value_error("controller: " + mismatch);
    options.controller = *kind;
  } else if (!controller.is_none()) {
    options.custom_controller = PythonControllerFactory(controller, log);
  }
  if (options.start == sim::EpisodeStart::kHome && !world.robot.home_rad)
    throw py::value_error("start='home': the robot of " + world.path +
                          " has no robot.home_deg; pass start='grasped'");
  return options;
}

// run_episode's C++ part: the result as `ajar run --json`'s text, and the traceback of a Python
// controller that raised ("" if none). With `trace_path` the trace is written there as
// `ajar run --trace` writes it.
std::pair<std::string, std::string> RunEpisode(const World& world, const py::object& mechanism_arg,
                                               const py::object& controller,
                                               const std::string& start, const py::object& params,
                                               const py::object& faults, std::uint64_t seed,
                                               const std::string& trace_path,
                                               const std::string& plugin) {
  const Mechanism mechanism = FindMechanism(world, mechanism_arg);
  const WorldSpec spec = EpisodeWorldSpec(mechanism, params, faults);
  auto log = std::make_shared<FailureLog>();
  sim::EpisodeOptions options = MakeOptions(spec, controller, start, seed, plugin, log);
  sim::EpisodeResult result;
  {
    py::gil_scoped_release release;
    std::unique_ptr<sim::TraceWriter> trace;
    if (!trace_path.empty()) {
      trace = std::make_unique<sim::TraceWriter>(trace_path,
                                                 robot::LoadRobotChain(spec.robot).num_joints());
      options.observer = [&trace](const sim::StepSample& sample) { trace->Write(sample); };
      trace->Describe(spec, mechanism.index, options);
      if (mechanism.random_seed)
        trace->DescribeExtra("random_mechanism_seed", std::to_string(*mechanism.random_seed));
    }
    result = sim::RunEpisode(spec, mechanism.index, options);
    if (trace) trace->Finish(result);
  }
  return {bench::ToJson(result).dump(), log->Get()};
}

// ---- The step API -----------------------------------------------------------------------------

// What the user's action says for the next step (set by Episode.step, read by ProxyController).
struct PendingAction {
  bool active = false;
  RobotCommand command;
};

// The episode's own controller, whose command an action replaces for one step. The law keeps
// running (its estimator follows the motion, for the observation), but while actions drive the
// robot its give-up verdict is not passed on: the user decides when to stop.
class ProxyController final : public robot::RobotController {
 public:
  ProxyController(std::unique_ptr<robot::RobotController> inner,
                  std::shared_ptr<PendingAction> pending)
      : inner_(std::move(inner)), pending_(std::move(pending)) {}
  void Start(const RobotState& state, const robot::TaskHint& hint) override {
    inner_->Start(state, hint);
  }
  void Update(const RobotState& state, RobotCommand* command) noexcept override {
    inner_->Update(state, command);
    overridden_ = pending_->active;
    if (overridden_) *command = pending_->command;
  }
  const robot::ControllerTelemetry& telemetry() const override {
    if (!overridden_) return inner_->telemetry();
    telemetry_ = inner_->telemetry();
    telemetry_.verdict = controller::StallVerdict::kWorking;
    return telemetry_;
  }
  const char* failure() const noexcept override { return inner_->failure(); }

 private:
  std::unique_ptr<robot::RobotController> inner_;
  std::shared_ptr<PendingAction> pending_;
  bool overridden_ = false;
  mutable robot::ControllerTelemetry telemetry_;
};

class StepEpisode {
 public:
  StepEpisode(const World& world, const py::object& mechanism_arg, const py::object& controller,
              const std::string& start, const py::object& params, const py::object& faults,
              std::uint64_t seed, const std::string& action_mode, py::object reward,
              double force_penalty)
      : mechanism_(FindMechanism(world, mechanism_arg)),
        spec_(EpisodeWorldSpec(mechanism_, params, faults)),
        log_(std::make_shared<FailureLog>()),
        pending_(std::make_shared<PendingAction>()),
        reward_(std::move(reward)),
        force_penalty_(force_penalty) {
    options_ = MakeOptions(spec_, controller, start, seed, "", log_);
    inner_ = sim::EpisodeController(spec_, mechanism_.index, options_);
    force_limit_N_ = inner_.force_limit_N;
    const robot::ControllerFactory inner = inner_;
    const std::shared_ptr<PendingAction> pending = pending_;
    options_.controller.reset();
    options_.custom_controller = robot::ControllerFactory{
        inner.name, inner.force_limit_N, [inner, pending](const robot::ControllerContext& c) {
          return std::make_unique<ProxyController>(inner.make(c), pending);
        }};
    const robot::RobotSpec robot = spec_.RobotForTask(mechanism_.index);
    num_joints_ = robot::LoadRobotChain(spec_.robot).num_joints();
    has_base_ = robot.mobile_base.has_value();
    const bool torque = robot.actuation == robot::Actuation::kTorque;
    const std::string mode = action_mode.empty() ? (torque ? "setpoint" : "velocity") : action_mode;
    if (mode == "setpoint") mode_ = CommandMode::kJointSetpoint;
    else if (mode == "torque") mode_ = CommandMode::kJointTorque;
    else if (mode == "velocity") mode_ = CommandMode::kJointVelocity;
    else
      throw py::value_error("action_mode: expected 'setpoint', 'torque' or 'velocity', got '" +
                            mode + "'");
    if (!robot::RobotTakes(robot.actuation, mode_))
      throw py::value_error("action_mode '" + mode + "': this robot takes " +
                            (torque ? "'setpoint' or 'torque'" : "'velocity'"));
    action_size_ = num_joints_ + (mode_ == CommandMode::kJointVelocity && has_base_ ? 3 : 0);
  }

  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed) options_.seed = *seed;
    pending_->active = false;
    {
      py::gil_scoped_release release;
      episode_ = std::make_unique<sim::Episode>(spec_, mechanism_.index, options_);
      episode_->Reset();
    }
    previous_opening_ = episode_->true_mechanism().opening;
    return py::make_tuple(Observation(), Info());
  }

  py::tuple Step(const py::object& action) {
    if (!episode_) throw std::runtime_error("step() before reset()");
    if (episode_->done()) throw std::runtime_error("step() after the episode ended: reset() it");
    pending_->active = !action.is_none();
    if (pending_->active) SetAction(action.cast<Eigen::VectorXd>());
    {
      py::gil_scoped_release release;
      episode_->Step();
    }
    pending_->active = false;
    py::dict obs = Observation();
    py::dict info = Info();
    const double opening = episode_->true_mechanism().opening;
    double reward = 0;
    if (!reward_.is_none()) {
      reward = reward_(obs, info).cast<double>();
    } else {
      const double target = spec_.mechanisms.at(mechanism_.index).target;
      reward = (opening - previous_opening_) / target;
      if (force_limit_N_ && *force_limit_N_ > 0)
        reward -= force_penalty_ *
                  std::max(0.0, episode_->true_handle_force_W().norm() / *force_limit_N_ - 1.0);
    }
    previous_opening_ = opening;
    bool terminated = false, truncated = false;
    if (episode_->done()) {
      const std::string reason = episode_->Result().reason;
      truncated = reason == "time-limit";
      terminated = !truncated;
    }
    return py::make_tuple(std::move(obs), reward, terminated, truncated, std::move(info));
  }

  std::string ResultJson() const {
    if (!episode_) throw std::runtime_error("result() before reset()");
    return bench::ToJson(episode_->Result()).dump();
  }
  std::string Traceback() const { return log_->Get(); }
  int num_joints() const { return num_joints_; }
  int action_size() const { return action_size_; }
  bool done() const { return episode_ && episode_->done(); }
  std::optional<double> force_limit_N() const { return force_limit_N_; }
  std::string mode_name() const {
    return mode_ == CommandMode::kJointSetpoint ? "setpoint"
           : mode_ == CommandMode::kJointTorque ? "torque"
                                                 : "velocity";
  }

 private:
  void SetAction(const Eigen::VectorXd& a) {
    if (a.size() != action_size_)
      throw py::value_error("action: expected " + std::to_string(action_size_) + " values (" +
                            mode_name() + (action_size_ > num_joints_ ? ", then the base's" : "") +
                            "), got " + std::to_string(a.size()));
    RobotCommand& c = pending_->command;
    c = episode_->last_command();
    c.mode = mode_;
    const VectorJ joints = a.head(num_joints_);
    if (mode_ == CommandMode::kJointSetpoint) c.q_d_rad = joints;
    else if (mode_ == CommandMode::kJointTorque) c.tau_Nm = joints;
    else c.qdot_rad_per_s = joints;
    if (action_size_ > num_joints_) c.base_velocity_W = a.tail<3>();
  }

  // What the robot senses (the controller's view, through the faults) and its estimator's state.
  py::dict Observation() const {
    const RobotState& s = episode_->seen_state();
    const robot::ControllerTelemetry& t = episode_->telemetry();
    py::dict obs;
    obs["time_s"] = s.time_s;
    obs["q"] = Eigen::VectorXd(s.q);
    obs["qdot"] = Eigen::VectorXd(s.qdot);
    if (s.has_joint_torque) obs["tau_J"] = Eigen::VectorXd(s.tau_J_Nm);
    if (s.has_wrench) {
      Eigen::Matrix<double, 6, 1> w;
      w << s.f_S, s.m_S;
      obs["wrench"] = w;
    }
    if (s.has_base) {
      obs["base_pose"] = s.base_pose_W;
      obs["base_velocity"] = s.base_velocity_W;
    }
    obs["d_hat"] = t.d_hat_W;
    obs["estimate_valid"] = t.estimate_valid;
    obs["f_hat"] = t.f_hat_WE;
    return obs;
  }

  // Ground truth, which the robot never sees.
  py::dict Info() const {
    const sim::MechanismTruth& m = episode_->true_mechanism();
    py::dict info;
    info["opening"] = m.opening;
    info["opening_rate"] = m.opening_rate;
    info["p_WH"] = m.p_WH;
    info["tangent_W"] = m.tangent_W;
    info["f_WH"] = episode_->true_handle_force_W();
    info["sim_time_s"] = episode_->sim_time_s();
    if (has_base_) info["X_WP"] = Matrix(episode_->true_platform_pose());
    if (episode_->done()) info["reason"] = episode_->Result().reason;
    return info;
  }

  Mechanism mechanism_;
  WorldSpec spec_;
  std::shared_ptr<FailureLog> log_;
  std::shared_ptr<PendingAction> pending_;
  py::object reward_;
  double force_penalty_ = 0;
  sim::EpisodeOptions options_;
  robot::ControllerFactory inner_;
  std::optional<double> force_limit_N_;
  std::unique_ptr<sim::Episode> episode_;
  int num_joints_ = 0;
  int action_size_ = 0;
  bool has_base_ = false;
  CommandMode mode_ = CommandMode::kJointSetpoint;
  double previous_opening_ = 0;
};

// ---- Sweeps ------------------------------------------------------------------------------------

// `ajar bench SUITE --out OUT --jobs N [--resume] --quiet`, its lines returned as JSON texts: the
// suite runner's pieces as BenchCommand::Run puts them together (no shard, no progress, no table).
std::vector<std::string> Bench(const std::string& suite_path, int jobs, const std::string& out_arg,
                               bool resume, bool force, const py::object& controller) {
  if (jobs < 1) throw py::value_error("jobs: expected an integer >= 1");
  bench::Suite suite = bench::LoadSuite(suite_path);
  if (!controller.is_none()) {
    if (py::isinstance(controller, py::module_::import("ajar").attr("Controller")))
      throw py::type_error("controller: a sweep makes one controller per episode: give the "
                           "ajar.Controller subclass (or a callable making one), not an instance");
    bench::UseController(&suite, PythonControllerFactory(controller, std::make_shared<FailureLog>()));
  }
  const bench::Shard shard;
  const std::string out = out_arg.empty() ? bench::DefaultOutputPath(suite, shard) : out_arg;
  {
    py::gil_scoped_release release;
    // As BenchCommand::Run: the output locked, a file with lines refused unless resumed or
    // forced, the inputs listed beside it. Episodes run in this process's threads (a Python
    // controller cannot run in a forked child).
    bench::SweepOutput output(out, resume  ? bench::OutputMode::kResume
                                   : force ? bench::OutputMode::kForce
                                           : bench::OutputMode::kNew);
    const bench::ResumeState resumed =
        resume ? bench::PrepareResume(&output, suite, shard, /*rerun_crashed=*/false)
               : bench::ResumeState{};
    if (output.regular()) bench::WriteInputsFile(out, suite);
    std::vector<long> ids;
    for (const bench::SuiteEpisode& e : suite.episodes)
      if (resumed.done.count(e.id) == 0) ids.push_back(e.id);
    bench::SweepOptions options;
    options.jobs = jobs;
    bench::RunSweep(suite, ids, options, output.file(), nullptr);
    output.Checkpoint();
  }
  std::vector<std::string> lines;
  for (const nlohmann::ordered_json& record : bench::ReadJsonLines(out).records)
    lines.push_back(record.dump());
  return lines;
}

// `ajar summary PATHS [--by KEYS] [--worst N] --json`'s object as text.
std::string Summary(const std::vector<std::string>& paths, const std::string& by, int worst) {
  py::gil_scoped_release release;
  std::ostringstream warnings;
  std::vector<nlohmann::ordered_json> records =
      bench::ReadSweepRecords(paths, "ajar.summary", warnings);
  if (records.empty()) throw py::value_error("ajar.summary: no episodes in the files given");
  bench::SummaryOptions options;
  options.program = "ajar";
  options.worst = worst;
  if (!by.empty()) {
    std::string error;
    const auto keys = bench::ParsePoolKeys(by, &error);
    if (!keys) throw py::value_error("by: " + error);
    options.by = *keys;
  }
  return bench::SummaryToJson(bench::Summarize(std::move(records), options)).dump();
}

// For bench/python_step_bench.py: the wall time of `steps` Step() calls of sim::Episode from C++
// (after its Reset()), the same episode StepEpisode steps from Python; fewer if it ends sooner.
std::pair<double, long> CppStepSeconds(const World& world, const py::object& mechanism_arg,
                                       const std::string& start, std::uint64_t seed, long steps) {
  const Mechanism mechanism = FindMechanism(world, mechanism_arg);
  const WorldSpec spec = EpisodeWorldSpec(mechanism, py::none(), py::none());
  const sim::EpisodeOptions options =
      MakeOptions(spec, py::none(), start, seed, "", std::make_shared<FailureLog>());
  py::gil_scoped_release release;
  sim::Episode episode(spec, mechanism.index, options);
  episode.Reset();
  long done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (; done < steps && !episode.done(); ++done) episode.Step();
  const auto t1 = std::chrono::steady_clock::now();
  return {std::chrono::duration<double>(t1 - t0).count(), done};
}

}  // namespace
}  // namespace ajar::python

using namespace ajar;          // NOLINT: the module's definitions below
using namespace ajar::python;  // NOLINT

PYBIND11_MODULE(_ajar, m) {
  m.doc() = "ajar's C++ core; use the package `ajar`";

  config_error_type = PyErr_NewExceptionWithDoc(
      "ajar.ConfigError",
      "An unusable input file or value: .file, .line (1-based; 0: none), .field, .value, "
      ".expected and .message (str() is the program's message)",
      PyExc_ValueError, nullptr);
  m.attr("ConfigError") = py::handle(config_error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      const py::object type = py::reinterpret_borrow<py::object>(config_error_type);
      py::object error = type(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("field") = e.field();
      error.attr("value") = e.value();
      error.attr("expected") = e.expected();
      error.attr("message") = e.message();
      PyErr_SetObject(config_error_type, error.ptr());
    }
  });

  py::class_<World>(m, "World", "A world file as read (ajar.load_world)")
      .def_property_readonly("path", [](const World& w) { return w.spec->path; })
      .def_property_readonly("params_path", [](const World& w) { return w.spec->params_path; })
      .def_property_readonly("time_step_s", [](const World& w) { return w.spec->time_step_s; })
      .def_property_readonly("robot_model", [](const World& w) { return w.spec->robot.model; })
      .def_property_readonly("has_home", [](const World& w) {
        return w.spec->robot.home_rad.has_value();
      })
      .def_property_readonly("mechanisms", [](const World& w) {
        std::vector<Mechanism> all;
        for (int i = 0; i < static_cast<int>(w.spec->mechanisms.size()); ++i)
          all.push_back({w.spec, i, std::nullopt, "", ""});
        return all;
      })
      .def("__repr__", [](const World& w) { return "<ajar.World " + w.spec->path + ">"; });

  py::class_<Mechanism>(m, "Mechanism", "A mechanism of a world, or a random one")
      .def_property_readonly("name", [](const Mechanism& x) { return x.spec().name; })
      .def_property_readonly("type",
                             [](const Mechanism& x) { return config::ToString(x.spec().type); })
      .def_property_readonly("target", [](const Mechanism& x) { return x.spec().target; })
      .def_property_readonly("opening_unit",
                             [](const Mechanism& x) { return x.spec().rotates() ? "rad" : "m"; })
      .def_property_readonly("time_limit_s",
                             [](const Mechanism& x) { return x.spec().time_limit_s; })
      .def_property_readonly("seed", [](const Mechanism& x) { return x.random_seed; })
      .def_property_readonly("kind", [](const Mechanism& x) { return x.kind; })
      .def_property_readonly("variant", [](const Mechanism& x) { return x.variant; })
      .def("__repr__", [](const Mechanism& x) {
        return "<ajar.Mechanism " + x.spec().name + " (" + config::ToString(x.spec().type) + ")>";
      });

  py::class_<Params>(m, "Params", "A parameter file and overrides (ajar.load_params)")
      .def_readonly("path", &Params::path)
      .def_property_readonly("overrides", [](const Params& p) {
        py::dict d;
        for (const bench::ParamOverride& o : p.overrides) d[py::str(o.path)] = o.value;
        return d;
      });

  m.def("_load_world", [](const std::string& path, const std::string& params) {
    py::gil_scoped_release release;
    return World{std::make_shared<const WorldSpec>(config::LoadWorldFile(path, params))};
  });
  m.def("_load_params", [](const std::string& path,
                           const std::vector<std::pair<std::string, std::string>>& overrides,
                           double time_step_s) {
    Params p{path, {}};
    for (const auto& [k, v] : overrides) p.overrides.push_back({k, v});
    WorldSpec world;
    world.params_path = path;
    world.time_step_s = time_step_s;
    bench::ParamsWithOverrides(world, p.overrides);  // checked now, and again at a world's step
    return p;
  });
  m.def("_random_mechanism", [](const World& world, std::uint64_t seed, const std::string& ranges) {
    py::gil_scoped_release release;
    const scenario::RandomMechanismRanges r = ranges.empty()
                                                  ? scenario::ShippedRandomMechanismRanges()
                                                  : scenario::LoadRandomMechanismRanges(ranges);
    const scenario::RandomMechanism drawn = scenario::DrawRandomMechanism(seed, r, *world.spec);
    return Mechanism{std::make_shared<const WorldSpec>(scenario::RandomMechanismWorld(*world.spec, drawn)),
                     0, seed, scenario::ToString(drawn.kind), drawn.variant};
  });
  m.def("_run_episode", &RunEpisode);
  m.def("_bench", &Bench);
  m.def("_summary", &Summary);
  m.def("_cpp_step_seconds", &CppStepSeconds);

  py::class_<RobotState>(m, "State",
                         "What the robot senses in one control period (the controller's view)")
      .def_readonly("time_s", &RobotState::time_s, "s since the hand-over")
      .def_property_readonly("q", [](const RobotState& s) { return Eigen::VectorXd(s.q); },
                             "joint positions, rad (n)")
      .def_property_readonly("qdot", [](const RobotState& s) { return Eigen::VectorXd(s.qdot); },
                             "joint velocities, rad/s (n)")
      .def_property_readonly(
          "tau_J",
          [](const RobotState& s) -> std::optional<Eigen::VectorXd> {
            if (!s.has_joint_torque) return std::nullopt;
            return Eigen::VectorXd(s.tau_J_Nm);
          },
          "joint torque sensors, N m (n), or None")
      .def_property_readonly(
          "wrench",
          [](const RobotState& s) -> std::optional<Eigen::Matrix<double, 6, 1>> {
            if (!s.has_wrench) return std::nullopt;
            Eigen::Matrix<double, 6, 1> w;
            w << s.f_S, s.m_S;
            return w;
          },
          "wrist force (N) and torque (N m) in the sensor frame (6), or None")
      .def_property_readonly(
          "base_pose",
          [](const RobotState& s) -> std::optional<Eigen::Vector3d> {
            if (!s.has_base) return std::nullopt;
            return s.base_pose_W;
          },
          "odometry x, y (m), yaw (rad) in W, or None")
      .def_property_readonly(
          "base_velocity",
          [](const RobotState& s) -> std::optional<Eigen::Vector3d> {
            if (!s.has_base) return std::nullopt;
            return s.base_velocity_W;
          },
          "odometry velocity in W (m/s, m/s, rad/s), or None");

  py::class_<RobotCommand>(m, "Command", "A command for the robot's actuators, of one mode")
      .def_static(
          "setpoint",
          [](const Eigen::VectorXd& q_d) {
            RobotCommand c;
            c.mode = CommandMode::kJointSetpoint;
            c.q_d_rad = ToVectorJ(q_d, "q_d");
            return c;
          },
          py::arg("q_d"), "joint set-points for the robot's impedance layer, rad (n)")
      .def_static(
          "torque",
          [](const Eigen::VectorXd& tau) {
            RobotCommand c;
            c.mode = CommandMode::kJointTorque;
            c.tau_Nm = ToVectorJ(tau, "tau");
            return c;
          },
          py::arg("tau"), "joint torques, N m (n)")
      .def_static(
          "velocity",
          [](const Eigen::VectorXd& qdot, const std::optional<Eigen::Vector3d>& base) {
            RobotCommand c;
            c.mode = CommandMode::kJointVelocity;
            c.qdot_rad_per_s = ToVectorJ(qdot, "qdot");
            c.base_velocity_W = base.value_or(Eigen::Vector3d::Zero());
            return c;
          },
          // None, not a zero vector, as the default: the module imports without NumPy.
          py::arg("qdot"), py::arg("base_velocity") = py::none(),
          "joint velocities, rad/s (n), and the platform's velocity in W (m/s, m/s, rad/s)")
      .def_property_readonly("mode", [](const RobotCommand& c) {
        return c.mode == CommandMode::kJointSetpoint ? "setpoint"
               : c.mode == CommandMode::kJointTorque ? "torque"
                                                      : "velocity";
      });

  py::class_<ContextView>(m, "Context",
                        "What the robot tells its controller at the start (ControllerContext)")
      .def_property_readonly("num_joints",
                             [](const ContextView& c) { return c.context().chain.num_joints(); })
      .def_property_readonly("actuation",
                             [](const ContextView& c) {
                               return c.context().actuation == robot::Actuation::kTorque
                                          ? "torque"
                                          : "velocity";
                             })
      .def_property_readonly("control_period_s",
                             [](const ContextView& c) { return c.context().control_period_s; })
      .def_property_readonly(
          "joint_lower", [](const ContextView& c) { return Eigen::VectorXd(c.context().joint_limits.lower); })
      .def_property_readonly(
          "joint_upper", [](const ContextView& c) { return Eigen::VectorXd(c.context().joint_limits.upper); })
      .def_property_readonly("velocity_limits", [](const ContextView& c) {
        return Eigen::VectorXd(c.context().velocity_limits_rad_per_s);
      })
      .def_property_readonly("effort_limits", [](const ContextView& c) {
        return Eigen::VectorXd(c.context().effort_limits_Nm);
      })
      .def_property_readonly("X_WB", [](const ContextView& c) { return Matrix(c.context().X_WB); },
                             "the arm base's pose in W at the start (4 x 4)")
      .def_property_readonly("gravity_W", [](const ContextView& c) { return c.context().gravity_W; })
      .def_property_readonly("initial_direction_W",
                             [](const ContextView& c) { return c.context().hint.initial_direction_W; },
                             "the task's first guess of the pull direction (unit, W)")
      .def_property_readonly("has_wrist_sensor",
                             [](const ContextView& c) { return c.context().wrist_sensor != nullptr; })
      .def_property_readonly("has_base",
                             [](const ContextView& c) { return c.context().platform != nullptr; })
      .def(
          "hand_pose",
          [](ContextView& c, const Eigen::VectorXd& q) {
            return Matrix(c.Kinematics(ToVectorJ(q, "q")).X_WE);
          },
          py::arg("q"), "X_WE (4 x 4) at q by the robot's model, the base at X_WB")
      .def(
          "hand_position",
          [](ContextView& c, const Eigen::VectorXd& q) {
            return Eigen::Vector3d(c.Kinematics(ToVectorJ(q, "q")).X_WE.translation());
          },
          py::arg("q"), "p_WE (3) at q")
      .def(
          "jacobian",
          [](ContextView& c, const Eigen::VectorXd& q) {
            const controller::Jacobian6 J = c.Jacobian(ToVectorJ(q, "q"));
            return Eigen::MatrixXd(J);
          },
          py::arg("q"), "J_WE (6 x n), [v; w] in W, at q");

  py::class_<StepEpisode>(m, "_Episode")
      .def(py::init<const World&, const py::object&, const py::object&, const std::string&,
                    const py::object&, const py::object&, std::uint64_t, const std::string&,
                    py::object, double>())
      .def("reset", &StepEpisode::Reset, py::arg("seed") = py::none())
      .def("step", &StepEpisode::Step, py::arg("action") = py::none())
      .def("_result_json", &StepEpisode::ResultJson)
      .def("_traceback", &StepEpisode::Traceback)
      .def_property_readonly("num_joints", &StepEpisode::num_joints)
      .def_property_readonly("action_size", &StepEpisode::action_size)
      .def_property_readonly("action_mode", &StepEpisode::mode_name)
      .def_property_readonly("done", &StepEpisode::done)
      .def_property_readonly("force_limit_N", &StepEpisode::force_limit_N);
}
