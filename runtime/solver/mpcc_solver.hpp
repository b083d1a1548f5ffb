#pragma once
// C++ handle on a generated MPCC solver, whichever airframe it was generated for: it talks to the
// solver only through loong_solver_interface (templates/sqp/loong_solver_interface.h), so the
// same code drives the checked-in default solver (linked) and one generated, compiled and
// loaded at run time from any airframe file (from_airframe). The solver struct lives in one
// buffer allocated here once; no call after construction allocates.
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "airframe/airframe.hpp"
#include "loong_solver_interface.h"

namespace loong::jit {
class SharedLibrary;
}

namespace loong::solver {

struct QpRecorder;

// Which QPs MpccSolver::record_qps writes.
enum class QpRecordMode { kAll, kFailed };

// Status codes of the generated solver (sqp_rti.h LRTI_STATUS_*).
enum class SolverStatus : int {
  kSolved = 0,
  kMaxIter = 1,
  kSoftened = 2,
  kNanInput = 3,
  kQpFailed = 4,
  kInvalidArgument = 5,
};
const char* to_string(SolverStatus status);

class MpccSolver {
 public:
  // A solver linked into this program (e.g. loong_default_interface()). Calls init().
  explicit MpccSolver(const loong_solver_interface* iface);
  // Generates the solver of `airframe_yaml` into `work_dir` (default: a cache folder under the
  // system temp directory keyed by the file's content), compiles it with the strict C flags and
  // loads it. Throws std::runtime_error (airframe error, compiler output) on failure.
  // arch_flags: extra target flags for the C compiler (e.g. "-march=native" to benchmark for
  // this machine's ISA); empty is the baseline ISA. Each flag set gets its own shared object.
  static MpccSolver from_airframe(const std::filesystem::path& airframe_yaml,
                                  const std::filesystem::path& work_dir = {},
                                  const std::string& arch_flags = {});
  // The same for an airframe already loaded (and possibly adjusted, e.g. with a closed-loop
  // collective floor): the cache folder is keyed by the generated code.
  static MpccSolver from_airframe(const airframe::Airframe& airframe,
                                  const std::filesystem::path& work_dir = {},
                                  const std::string& arch_flags = {});
  // Loads an already generated solver folder (<dir>/<name>_solver.c etc.), compiling it first.
  static MpccSolver from_generated_dir(const std::filesystem::path& dir, const std::string& name,
                                       const std::filesystem::path& build_dir = {},
                                       const std::string& arch_flags = {});
  ~MpccSolver();
  MpccSolver(MpccSolver&&) noexcept;
  MpccSolver& operator=(MpccSolver&&) noexcept;

  const loong_solver_interface& iface() const { return *iface_; }
  int nx() const { return iface_->nx; }
  int nu() const { return iface_->nu; }
  int horizon() const { return iface_->n; }
  int np() const { return iface_->np; }
  double dt() const { return iface_->dt; }

  void init();
  SolverStatus reset(std::span<const double> x);
  SolverStatus set_x0(std::span<const double> x0);
  SolverStatus set_params(int k, std::span<const double> p);
  // Rows D x[0..ng_cols) <= d of stage k (D: rows x ng_cols, or rows x 3 for rows on the
  // positions only: the other columns are zero).
  SolverStatus set_corridor(int k, const Eigen::Ref<const Eigen::MatrixXd>& D,
                            const Eigen::Ref<const Eigen::VectorXd>& d);
  void clear_corridor();
  // preparation, feedback, rti_step and solve return kInvalidArgument (and change nothing)
  // when an option cannot mean anything: qp_tol not finite > 0, accept_tol, slack_tol or
  // kkt_tol not finite >= 0, qp_max_iter < 1 (solve: also max_iter < 0).
  SolverStatus preparation();
  SolverStatus feedback();
  SolverStatus rti_step();
  SolverStatus solve(int max_iter);
  void shift();

  std::span<const double> x(int k) const;  // predicted state of stage k
  std::span<const double> u(int k) const;
  std::span<const double> slack(int k) const;
  lrti_options& options();
  const lrti_stats& stats() const;
  void* raw() { return memory_.get(); }

  // Writes the QP of every later feedback() (kAll) or of those whose QP was not solved
  // (kFailed: any LQP status but SOLVED) to dir/qp_<NNNNNN>.lqp (solver/qp_record.hpp: the data,
  // the warm-start point, the loop's tolerances and its status), at most max_records files.
  // Recording allocates and writes files: a diagnostic, not for timed runs (the solver's own
  // phase clock, which benchmarks read, does not include it). The constructor turns it on when
  // the environment has LOONG_QP_RECORD=DIR (LOONG_QP_RECORD_FAILED=1: only failed QPs;
  // LOONG_QP_RECORD_MAX=N: at most N files, default 100000).
  void record_qps(const std::filesystem::path& dir, QpRecordMode mode, int max_records = 100000);
  void stop_recording();

 private:
  MpccSolver(std::shared_ptr<jit::SharedLibrary> library, const loong_solver_interface* iface);
  std::shared_ptr<jit::SharedLibrary> library_;  // keeps a loaded solver's code alive
  const loong_solver_interface* iface_ = nullptr;
  struct FreeDeleter {
    void operator()(void* p) const;
  };
  std::unique_ptr<void, FreeDeleter> memory_;
  std::unique_ptr<QpRecorder> recorder_;
};

}  // namespace loong::solver
