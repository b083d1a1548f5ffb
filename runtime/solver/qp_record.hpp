#pragma once
// Recorded OCP QPs (templates/qp/ocp_qp.h): the QPs a closed-loop run solved, written one file per
// QP so that anyone can replay them cold and warm (bench/solver/bench_qp_replay) and compare QP
// variants on the same problems. The runtime solver wrapper writes them (MpccSolver::record_qps,
// or the environment variable LOONG_QP_RECORD=DIR, see mpcc_solver.hpp).
//
// File format (".lqp", little-endian, no padding; version 2, version 1 still read):
//   8 bytes   magic "LOONGQP" followed by the byte 0x01
//   16 int32  version (2), nx, nu, n, nbx, nbx_a, ng, ng_a, ngc, ngc_a, g_first, g_last,
//             warm (1: the loop warm-started this QP from the point below), max_iter,
//             recorded status (LQP_STATUS_* the loop's solver returned, -1 unknown),
//             recorded iterations
//   4 double  tol_stat, tol_eq, tol_ineq, tol_comp (absolute: the loop scales them itself and
//             solves with opts.tol_scaled = 0)
//   2 int32   (version 2 only) ngen, ngen_a: the general rows lg <= Cg x + Dg u <= ug of every
//             stage k = 0..n (ocp_qp.h), ngen_a = max(1, ngen); version 1 files have none
//   nbx_a int32  idxbx
//   doubles   the data arrays in this order (row-major, sizes as in ocp_qp.h with ngs =
//             g_last - g_first + 1): x0[nx], A[n][nx][nx], B[n][nx][nu], c[n][nx],
//             Q[n+1][nx][nx], S[n][nu][nx], R[n][nu][nu], q[n+1][nx], r[n][nu], lbu[n][nu],
//             ubu[n][nu], lbx[n+1][nbx_a], ubx[n+1][nbx_a], D[ngs][ng_a][ngc_a], d, zl, Zl
//             [ngs][ng_a]; then the warm-start point: x[n+1][nx], u[n][nu], pi[n][nx],
//             lam_lbu, lam_ubu [n][nu], lam_lbx, lam_ubx [n+1][nbx_a], lam_g, s, lam_s [ngs][ng_a]
//   bytes     mask_lbu, mask_ubu [n][nu], mask_lbx, mask_ubx [n+1][nbx_a], mask_g [ngs][ng_a]
//   version 2, after the version-1 arrays: doubles Cg[n+1][ngen_a][nx], Dg[n+1][ngen_a][nu], lg,
//             ug, zl_gen, Zl_gen [n+1][ngen_a]; the warm-start point's lam_lg, lam_ug, sl, su,
//             lam_sl, lam_su [n+1][ngen_a]; bytes mask_lg, mask_ug, soft_gen [n+1][ngen_a]
// (Before version 2 the recorder left the general rows out: a constrained airframe's QP replayed
// without them.)
// read_qp_record checks the magic, the version, the consistency of the dimensions and that the
// file has exactly the size they imply.
#include <filesystem>
#include <string>
#include <vector>

#include "loong_solver_interface.h"

namespace loong::solver {

struct QpDims {
  int nx = 0, nu = 0, n = 0, nbx = 0, nbx_a = 1, ng = 0, ng_a = 1, ngc = 0, ngc_a = 1;
  int g_first = 1, g_last = 1;
  int ngen = 0, ngen_a = 1;  // general rows per stage (stages 0..n), max(1, ngen)
  std::vector<int> idxbx;    // nbx_a entries
  int ngs() const { return g_last - g_first + 1; }
  bool operator==(const QpDims& o) const = default;
};

struct RecordedQp {
  QpDims dims;
  int warm = 0;
  int max_iter = 50;
  int recorded_status = -1, recorded_iter = 0;
  double tol_stat = 1e-7, tol_eq = 1e-7, tol_ineq = 1e-7, tol_comp = 1e-7;
  std::vector<double> x0, A, B, c, Q, S, R, q, r, lbu, ubu, lbx, ubx, D, d, zl, Zl;
  std::vector<double> x, u, pi, lam_lbu, lam_ubu, lam_lbx, lam_ubx, lam_g, s, lam_s;
  std::vector<unsigned char> mask_lbu, mask_ubu, mask_lbx, mask_ubx, mask_g;
  // General rows (version 2; from a version-1 file: sized for ngen = 0, rows disabled).
  std::vector<double> Cg, Dg, lg, ug, zl_gen, Zl_gen;
  std::vector<double> lam_lg, lam_ug, sl, su, lam_sl, lam_su;
  std::vector<unsigned char> mask_lg, mask_ug, soft_gen;
};

// Dimensions of a generated solver's QP.
QpDims qp_dims_of(const lrti_qp_view& v);
// The QP data of `data` (the QP as the solver built it) and the starting point of `warm` (the
// solution arrays of a view taken before the solve), sized by the dimensions of `data`.
RecordedQp record_from_views(const lrti_qp_view& data, const lrti_qp_view& warm);

void write_qp_record(const std::filesystem::path& file, const RecordedQp& qp);
// Throws std::runtime_error ("file: reason") on a bad magic/version, inconsistent dimensions or
// a size that does not match them.
RecordedQp read_qp_record(const std::filesystem::path& file);
// The *.lqp files of a folder, sorted by name (the recorder numbers them in solve order).
std::vector<std::filesystem::path> list_qp_records(const std::filesystem::path& dir);

}  // namespace loong::solver
