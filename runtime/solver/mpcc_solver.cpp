#include "solver/mpcc_solver.hpp"

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "airframe/airframe.hpp"
#include "frontend/cycle_profile.hpp"
#include "jit/c_compiler.hpp"
#include "jit/compile_cache.hpp"
#include "jit/shared_library.hpp"
#include "solver/qp_record.hpp"
#include "solver/solver_codegen.hpp"

namespace loong::solver {

const char* to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::kSolved:
      return "solved";
    case SolverStatus::kMaxIter:
      return "max-iterations";
    case SolverStatus::kSoftened:
      return "infeasible-softened";
    case SolverStatus::kNanInput:
      return "nan-input";
    case SolverStatus::kQpFailed:
      return "qp-failed";
    case SolverStatus::kInvalidArgument:
      return "invalid-argument";
  }
  return "unknown";
}

// The QP recorder (record_qps): the warm-start point is copied before feedback() (the QP solver
// overwrites it), the data after (feedback() sets x0 before the solve, which leaves the data as
// it was).
struct QpRecorder {
  std::filesystem::path dir;
  QpRecordMode mode = QpRecordMode::kAll;
  int max_records = 0, written = 0, seen = 0;
  RecordedQp warm_point;
};

void MpccSolver::FreeDeleter::operator()(void* p) const {
  std::free(p);
}

namespace {

SolverStatus as_status(int code) {
  return static_cast<SolverStatus>(code);
}

// Options that cannot mean anything: a NaN, infinite, zero or negative tolerance, an iteration
// cap below one. The C solver would run with them (NaN comparisons are false: every QP at its
// cap) without a NaN in the plan; here they are an invalid argument before any work.
bool options_valid(const lrti_options& o) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  return o.qp_max_iter >= 1 && positive(o.qp_tol) && non_negative(o.accept_tol) &&
         non_negative(o.slack_tol) && non_negative(o.kkt_tol);
}

// The compiled solver of a folder's compile units for these target flags, from the private
// per-user cache of compiled objects (jit/compile_cache.hpp: loaded only when the recorded hash
// of the folder's sources and the flags match; built under a unique name and renamed).
std::filesystem::path build_shared_object(const std::filesystem::path& dir, const std::string& name,
                                          const std::vector<std::string>& units,
                                          const std::filesystem::path& build_dir,
                                          const std::string& arch_flags) {
  std::vector<std::filesystem::path> sources;
  for (const auto& u : units) sources.push_back(dir / u);
  jit::CompileOptions opts;
  opts.optimisation = "-O3";
  opts.extra_flags = arch_flags;
  opts.include_dirs.push_back(dir);
  return jit::cached_shared_object(sources, dir, build_dir, name + "_solver", opts);
}

// Makes `dir` hold exactly the generated code: written into a unique staging folder, kept when
// `dir` already has the same sources (hash of every .c/.h), else swapped in for it. No fixed
// temporary name that two processes could share.
void install_generated(const SolverCodegenResult& code, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir.parent_path());
  const fs::path staging = jit::unique_temp_path(dir);
  code.write(staging);
  const std::uint64_t want = jit::hash_source_folder(staging);
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(dir, ec)) && jit::hash_source_folder(dir) == want) {
    fs::remove_all(staging, ec);
    return;
  }
  if (fs::exists(fs::symlink_status(dir, ec))) {
    const fs::path old = jit::unique_temp_path(dir);
    fs::rename(dir, old, ec);
    fs::remove_all(old, ec);
  }
  fs::rename(staging, dir, ec);
  if (ec) {  // another process installed it first: it must hold the same code
    fs::remove_all(staging, ec);
    if (!fs::is_directory(fs::symlink_status(dir, ec)) || jit::hash_source_folder(dir) != want)
      throw std::runtime_error("cannot install generated solver " + dir.string());
  }
}

}  // namespace

MpccSolver::MpccSolver(const loong_solver_interface* iface) : MpccSolver(nullptr, iface) {}

MpccSolver::MpccSolver(std::shared_ptr<jit::SharedLibrary> library,
                       const loong_solver_interface* iface)
    : library_(std::move(library)), iface_(iface) {
  if (iface_ == nullptr) throw std::invalid_argument("MpccSolver: null solver interface");
  if (iface_->abi_version != LOONG_SOLVER_ABI_VERSION) {
    throw std::runtime_error("MpccSolver: solver " + std::string(iface_->name) +
                             " has ABI version " + std::to_string(iface_->abi_version) +
                             ", this program expects " + std::to_string(LOONG_SOLVER_ABI_VERSION) +
                             " (regenerate it)");
  }
  // 64-byte alignment: the QP kernels vectorise over the stage arrays.
  const std::size_t size = (iface_->solver_size + 63) / 64 * 64;
  memory_.reset(std::aligned_alloc(64, size));
  if (!memory_) throw std::bad_alloc();
  init();
  if (const char* dir = std::getenv("LOONG_QP_RECORD"); dir != nullptr && *dir != '\0') {
    const char* failed = std::getenv("LOONG_QP_RECORD_FAILED");
    const char* max = std::getenv("LOONG_QP_RECORD_MAX");
    record_qps(dir,
               failed != nullptr && std::string(failed) == "1" ? QpRecordMode::kFailed
                                                               : QpRecordMode::kAll,
               max != nullptr ? std::atoi(max) : 100000);
  }
}

void MpccSolver::record_qps(const std::filesystem::path& dir, QpRecordMode mode, int max_records) {
  std::filesystem::create_directories(dir);
  recorder_ = std::make_unique<QpRecorder>();
  recorder_->dir = dir;
  recorder_->mode = mode;
  recorder_->max_records = max_records;
}

void MpccSolver::stop_recording() {
  recorder_.reset();
}

MpccSolver::~MpccSolver() = default;
MpccSolver::MpccSolver(MpccSolver&&) noexcept = default;
MpccSolver& MpccSolver::operator=(MpccSolver&&) noexcept = default;

MpccSolver MpccSolver::from_generated_dir(const std::filesystem::path& dir, const std::string& name,
                                          const std::filesystem::path& build_dir,
                                          const std::string& arch_flags) {
  const std::vector<std::string> units{name + "_model.c", name + "_ocp.c", name + "_solver.c"};
  for (const auto& u : units) {
    if (!std::filesystem::exists(dir / u)) {
      throw std::runtime_error("generated solver folder " + dir.string() + " has no " + u);
    }
  }
  const auto so =
      build_shared_object(dir, name, units, build_dir.empty() ? dir : build_dir, arch_flags);
  auto lib = std::make_shared<jit::SharedLibrary>(so);
  using InterfaceFn = const loong_solver_interface*();
  const loong_solver_interface* iface = lib->function<InterfaceFn>(name + "_interface")();
  return MpccSolver(std::move(lib), iface);
}

MpccSolver MpccSolver::from_airframe(const std::filesystem::path& airframe_yaml,
                                     const std::filesystem::path& work_dir,
                                     const std::string& arch_flags) {
  return from_airframe(airframe::load_airframe(airframe_yaml.string()), work_dir, arch_flags);
}

MpccSolver MpccSolver::from_airframe(const airframe::Airframe& af,
                                     const std::filesystem::path& work_dir,
                                     const std::string& arch_flags) {
  const SolverCodegenResult code = generate_solver_code(af);
  // Key the folder by the generated text: a changed airframe or generator gets a fresh build.
  std::size_t h = std::hash<std::string>{}(code.model.module.source() + code.ocp.source());
  for (const auto& f : code.files) h ^= std::hash<std::string>{}(f.second) + 0x9e3779b9 + (h << 6);
  std::ostringstream key;
  key << code.name << '-' << std::hex << h;
  // Default: the user's private cache (0700, checked), never a directory others can write.
  const auto dir = (work_dir.empty() ? jit::private_cache_dir("solvers") : work_dir) / key.str();
  install_generated(code, dir);
  return from_generated_dir(dir, code.name, {}, arch_flags);
}

void MpccSolver::init() {
  iface_->init(raw());
}
SolverStatus MpccSolver::reset(std::span<const double> x) {
  if (static_cast<int>(x.size()) != nx()) return SolverStatus::kInvalidArgument;
  return as_status(iface_->reset(raw(), x.data()));
}
SolverStatus MpccSolver::set_x0(std::span<const double> x0) {
  if (static_cast<int>(x0.size()) != nx()) return SolverStatus::kInvalidArgument;
  return as_status(iface_->set_x0(raw(), x0.data()));
}
SolverStatus MpccSolver::set_params(int k, std::span<const double> p) {
  if (static_cast<int>(p.size()) != np()) return SolverStatus::kInvalidArgument;
  return as_status(iface_->set_params(raw(), k, p.data()));
}
SolverStatus MpccSolver::set_corridor(int k, const Eigen::Ref<const Eigen::MatrixXd>& D,
                                      const Eigen::Ref<const Eigen::VectorXd>& d) {
  const int rows = static_cast<int>(D.rows());
  // Position-only rows (3 columns) are padded with zeros on the other row columns.
  const int cols = static_cast<int>(D.cols());
  if ((cols != iface_->ng_cols && cols != 3) || cols > iface_->ng_cols || d.size() != rows ||
      rows > iface_->ng) {
    return SolverStatus::kInvalidArgument;
  }
  // Row-major copy into a fixed buffer (no allocation: ng x ng_cols is small).
  constexpr int kMaxEntries = 64 * 8;
  double buf_D[kMaxEntries];
  double buf_d[64];
  if (rows > 64 || rows * iface_->ng_cols > kMaxEntries) return SolverStatus::kInvalidArgument;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < iface_->ng_cols; ++j)
      buf_D[i * iface_->ng_cols + j] = j < cols ? D(i, j) : 0.0;
    buf_d[i] = d[i];
  }
  return as_status(iface_->set_corridor(raw(), k, rows, buf_D, buf_d));
}
void MpccSolver::clear_corridor() {
  iface_->clear_corridor(raw());
}
SolverStatus MpccSolver::preparation() {
  if (!options_valid(options())) return SolverStatus::kInvalidArgument;
  const frontend::PhaseScope timed(frontend::CyclePhase::kPreparation);
  return as_status(iface_->preparation(raw()));
}
SolverStatus MpccSolver::feedback() {
  if (!options_valid(options())) return SolverStatus::kInvalidArgument;
  const bool record = recorder_ && recorder_->written < recorder_->max_records;
  lrti_qp_view view{};
  if (record) {
    iface_->qp_view(raw(), &view);
    recorder_->warm_point = record_from_views(view, view);
  }
  SolverStatus st;
  {
    const frontend::PhaseScope timed(frontend::CyclePhase::kFeedback);
    st = as_status(iface_->feedback(raw()));
  }
  if (record) {
    const lrti_stats& s = stats();
    ++recorder_->seen;
    if (recorder_->mode == QpRecordMode::kAll || s.qp_status != 0) {
      iface_->qp_view(raw(), &view);
      RecordedQp qp = record_from_views(view, view);
      const RecordedQp& w = recorder_->warm_point;
      qp.x = w.x;
      qp.u = w.u;
      qp.pi = w.pi;
      qp.lam_lbu = w.lam_lbu;
      qp.lam_ubu = w.lam_ubu;
      qp.lam_lbx = w.lam_lbx;
      qp.lam_ubx = w.lam_ubx;
      qp.lam_g = w.lam_g;
      qp.s = w.s;
      qp.lam_s = w.lam_s;
      qp.lam_lg = w.lam_lg;
      qp.lam_ug = w.lam_ug;
      qp.sl = w.sl;
      qp.su = w.su;
      qp.lam_sl = w.lam_sl;
      qp.lam_su = w.lam_su;
      // The loop warm-starts when it has multipliers (sqp_rti.c: cleared to zero otherwise).
      bool have_multipliers = false;
      for (const auto* v : {&w.lam_lbu, &w.lam_ubu, &w.lam_lbx, &w.lam_ubx, &w.lam_g, &w.lam_s,
                            &w.lam_lg, &w.lam_ug, &w.lam_sl, &w.lam_su})
        for (double l : *v) have_multipliers = have_multipliers || l != 0.0;
      const lrti_options& o = *iface_->options(raw());
      qp.warm = o.qp_warm_start && have_multipliers ? 1 : 0;
      qp.max_iter = o.qp_max_iter;
      const double scale = o.qp_tol_absolute ? 1.0 : s.kkt_scale;
      qp.tol_eq = qp.tol_ineq = o.qp_tol;
      qp.tol_stat = qp.tol_comp = o.qp_tol * scale;
      qp.recorded_status = s.qp_status;
      qp.recorded_iter = s.qp_iter;
      char name[32];
      std::snprintf(name, sizeof(name), "qp_%06d.lqp", recorder_->seen - 1);
      write_qp_record(recorder_->dir / name, qp);
      ++recorder_->written;
    }
  }
  if (frontend::CycleProfile* c = frontend::active_cycle_profile)
    c->qp_iterations += stats().qp_iter;
  return st;
}
SolverStatus MpccSolver::rti_step() {
  if (!options_valid(options())) return SolverStatus::kInvalidArgument;
  if (recorder_) {  // the same two phases, so that the QP is recorded
    const SolverStatus st = as_status(iface_->preparation(raw()));
    return st == SolverStatus::kSolved ? feedback() : st;
  }
  return as_status(iface_->rti_step(raw()));
}
SolverStatus MpccSolver::solve(int max_iter) {
  if (max_iter < 0 || !options_valid(options())) return SolverStatus::kInvalidArgument;
  return as_status(iface_->solve(raw(), max_iter));
}
void MpccSolver::shift() {
  iface_->shift(raw());
}

std::span<const double> MpccSolver::x(int k) const {
  if (k < 0 || k > horizon()) throw std::out_of_range("MpccSolver::x: stage out of range");
  return {iface_->x(memory_.get(), k), static_cast<std::size_t>(nx())};
}
std::span<const double> MpccSolver::u(int k) const {
  if (k < 0 || k >= horizon()) throw std::out_of_range("MpccSolver::u: stage out of range");
  return {iface_->u(memory_.get(), k), static_cast<std::size_t>(nu())};
}
std::span<const double> MpccSolver::slack(int k) const {
  if (k < iface_->g_first || k > iface_->g_last) {
    throw std::out_of_range("MpccSolver::slack: stage outside the corridor range");
  }
  return {iface_->slack(memory_.get(), k), static_cast<std::size_t>(iface_->ng)};
}
lrti_options& MpccSolver::options() {
  return *iface_->options(raw());
}
const lrti_stats& MpccSolver::stats() const {
  return *iface_->stats(memory_.get());
}

}  // namespace loong::solver
