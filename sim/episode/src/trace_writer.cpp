#include "ajar/sim/trace_writer.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace ajar::sim {

using config::MechanismSpec;
using config::WorldSpec;
using robot::ControllerFactory;
using robot::ControllerTelemetry;
using robot::RobotSpec;

namespace {

void Header3(std::FILE* f, const char* name) {
  std::fprintf(f, ",%s_x,%s_y,%s_z", name, name, name);
}
void Row3(std::FILE* f, const Eigen::Vector3d& v) {
  std::fprintf(f, ",%.9g,%.9g,%.9g", v.x(), v.y(), v.z());
}

// `path` made absolute against the working folder and normalised; as given if that fails.
std::string AbsolutePath(const std::string& path) {
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(path, error);
  return error ? path : absolute.lexically_normal().string();
}

}  // namespace

TraceWriter::TraceWriter(const std::string& path, int num_joints)
    : path_(path), num_joints_(num_joints) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write the trace file '" + path + "'");
}

void TraceWriter::Describe(const WorldSpec& world, int mechanism_index,
                           const EpisodeOptions& options) {
  const MechanismSpec& mechanism = world.mechanisms.at(mechanism_index);
  const RobotSpec robot = world.RobotForTask(mechanism_index);
  const ControllerFactory controller = EpisodeController(world, mechanism_index, options);
  // Absolute paths, so that `ajar replay` finds the files from any folder.
  std::fprintf(file_, "# world: %s\n# params: %s\n# mechanism: %s\n# controller: %s\n",
               AbsolutePath(world.path).c_str(), AbsolutePath(world.params_path).c_str(),
               mechanism.name.c_str(), controller.name.c_str());
  std::fprintf(file_, "# opening_unit: %s\n# target: %.9g\n", mechanism.rotates() ? "rad" : "m",
               mechanism.target);
  if (controller.force_limit_N)
    std::fprintf(file_, "# force_limit_N: %.9g\n", *controller.force_limit_N);
  std::fprintf(file_, "# has_base: %d\n", robot.mobile_base ? 1 : 0);
}

void TraceWriter::DescribeExtra(const std::string& key, const std::string& value) {
  std::fprintf(file_, "# %s: %s\n", key.c_str(), value.c_str());
}

void TraceWriter::Finish(const EpisodeResult& result) {
  if (!wrote_column_names_) WriteColumnNames();
  // A reason is one line ("diverged: <what>"); a newline in it would end the comment early.
  std::string reason = result.reason;
  for (char& ch : reason)
    if (ch == '\n' || ch == '\r') ch = ' ';
  std::fprintf(file_, "# success: %d\n# reason: %s\n# time_s: %.6f\n", result.success ? 1 : 0,
               reason.c_str(), result.time_s);
  // The rows' writes are not checked as they go (a step does not throw); a failed one leaves the
  // stream's error flag, and the flush of the last buffer may fail too.
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed || !closed)
    throw std::runtime_error("cannot write the trace file '" + path_ +
                             "' (disk full?): it is incomplete");
}

void TraceWriter::WriteColumnNames() {
  wrote_column_names_ = true;
  std::fprintf(file_, "time_s,opening");
  for (const char* name : {"f_WH_N", "tangent_W", "p_WH_m", "d_hat_W", "explore_W", "f_hat_WE_N"})
    Header3(file_, name);
  std::fprintf(file_, ",exploration_scale,searching");
  for (int i = 0; i < num_joints_; ++i) std::fprintf(file_, ",q%d_rad", i);
  for (int i = 0; i < num_joints_; ++i) std::fprintf(file_, ",q_d%d_rad", i);
  std::fprintf(file_, ",base_x_m,base_y_m,base_yaw_rad,quality,min_zone_distance_m");
  Header3(file_, "base_command_W");
  Header3(file_, "quality_gradient");
  std::fprintf(file_, ",estimate_valid\n");
}

TraceWriter::~TraceWriter() {
  if (file_ == nullptr) return;
  if (!wrote_column_names_) WriteColumnNames();
  std::fclose(file_);
}

void TraceWriter::Write(const StepSample& s) {
  if (!wrote_column_names_) WriteColumnNames();
  const ControllerTelemetry& t = *s.telemetry;
  std::fprintf(file_, "%.6f,%.9g", s.time_s, s.opening);
  for (const Eigen::Vector3d* v :
       {&s.f_WH, &s.tangent_W, &s.p_WH, &t.d_hat_W, &t.explore_W, &t.f_hat_WE})
    Row3(file_, *v);
  std::fprintf(file_, ",%.6g,%d", t.exploration_scale, t.searching ? 1 : 0);
  for (int i = 0; i < num_joints_; ++i) std::fprintf(file_, ",%.9g", s.state->q[i]);
  // A controller of one's own may leave its telemetry's q_d unset (or of another size): nan then.
  for (int i = 0; i < num_joints_; ++i)
    std::fprintf(file_, ",%.9g",
                 i < t.q_d.size() ? t.q_d[i] : std::numeric_limits<double>::quiet_NaN());
  const Eigen::Vector3d x_W = s.X_WP.linear().col(0);
  std::fprintf(file_, ",%.9g,%.9g,%.9g,%.9g,%.9g", s.X_WP.translation().x(),
               s.X_WP.translation().y(), std::atan2(x_W.y(), x_W.x()), t.quality,
               t.min_zone_distance_m);
  Row3(file_, t.base_command_W);
  Row3(file_, t.quality_gradient);
  std::fprintf(file_, ",%d\n", t.estimate_valid ? 1 : 0);
}

}  // namespace ajar::sim
