#include "solver/qp_record.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace loong::solver {

namespace {

constexpr char kMagic[8] = {'L', 'O', 'O', 'N', 'G', 'Q', 'P', 1};
constexpr int kVersion = 2;
constexpr int kHeaderInts = 16;

// Visits every array of the record in file order: f(vector<double>&, size) for the doubles,
// then g(vector<unsigned char>&, size) for the masks. Q (std::vector<T> of either record
// constness) is RecordedQp or const RecordedQp.
template <class R, class F, class G>
void for_each_array(R& qp, F&& f, G&& g) {
  const QpDims& m = qp.dims;
  const std::size_t nx = m.nx, nu = m.nu, n = m.n, nbx = m.nbx_a, ng = m.ng_a, ngc = m.ngc_a;
  const std::size_t ngs = static_cast<std::size_t>(m.ngs());
  f(qp.x0, nx);
  f(qp.A, n * nx * nx);
  f(qp.B, n * nx * nu);
  f(qp.c, n * nx);
  f(qp.Q, (n + 1) * nx * nx);
  f(qp.S, n * nu * nx);
  f(qp.R, n * nu * nu);
  f(qp.q, (n + 1) * nx);
  f(qp.r, n * nu);
  f(qp.lbu, n * nu);
  f(qp.ubu, n * nu);
  f(qp.lbx, (n + 1) * nbx);
  f(qp.ubx, (n + 1) * nbx);
  f(qp.D, ngs * ng * ngc);
  f(qp.d, ngs * ng);
  f(qp.zl, ngs * ng);
  f(qp.Zl, ngs * ng);
  f(qp.x, (n + 1) * nx);
  f(qp.u, n * nu);
  f(qp.pi, n * nx);
  f(qp.lam_lbu, n * nu);
  f(qp.lam_ubu, n * nu);
  f(qp.lam_lbx, (n + 1) * nbx);
  f(qp.lam_ubx, (n + 1) * nbx);
  f(qp.lam_g, ngs * ng);
  f(qp.s, ngs * ng);
  f(qp.lam_s, ngs * ng);
  g(qp.mask_lbu, n * nu);
  g(qp.mask_ubu, n * nu);
  g(qp.mask_lbx, (n + 1) * nbx);
  g(qp.mask_ubx, (n + 1) * nbx);
  g(qp.mask_g, ngs * ng);
}

// The general rows' arrays (version 2), in file order, as for_each_array.
template <class R, class F, class G>
void for_each_gen_array(R& qp, F&& f, G&& g) {
  const QpDims& m = qp.dims;
  const std::size_t nx = m.nx, nu = m.nu, n = m.n, ne = m.ngen_a;
  f(qp.Cg, (n + 1) * ne * nx);
  f(qp.Dg, (n + 1) * ne * nu);
  f(qp.lg, (n + 1) * ne);
  f(qp.ug, (n + 1) * ne);
  f(qp.zl_gen, (n + 1) * ne);
  f(qp.Zl_gen, (n + 1) * ne);
  f(qp.lam_lg, (n + 1) * ne);
  f(qp.lam_ug, (n + 1) * ne);
  f(qp.sl, (n + 1) * ne);
  f(qp.su, (n + 1) * ne);
  f(qp.lam_sl, (n + 1) * ne);
  f(qp.lam_su, (n + 1) * ne);
  g(qp.mask_lg, (n + 1) * ne);
  g(qp.mask_ug, (n + 1) * ne);
  g(qp.soft_gen, (n + 1) * ne);
}

// Every array of the record (version 2 order).
template <class R, class F, class G>
void for_each_array_v2(R& qp, F&& f, G&& g) {
  for_each_array(qp, f, g);
  for_each_gen_array(qp, f, g);
}

std::size_t payload_bytes(const RecordedQp& qp, int version) {
  std::size_t bytes = 0;
  auto f = [&](const std::vector<double>&, std::size_t n) { bytes += n * sizeof(double); };
  auto g = [&](const std::vector<unsigned char>&, std::size_t n) { bytes += n; };
  if (version >= 2)
    for_each_array_v2(qp, f, g);
  else
    for_each_array(qp, f, g);
  return bytes;
}

void check_dims(const QpDims& m, const std::string& where) {
  auto bad = [&](const std::string& why) { throw std::runtime_error(where + ": " + why); };
  constexpr int kMax = 4096;  // far above any airframe; keeps the size products in range
  for (int v : {m.nx, m.nu, m.n, m.nbx, m.ng, m.ngc})
    if (v < 0 || v > kMax) bad("dimension out of range");
  if (m.nx < 1 || m.nu < 1 || m.n < 1) bad("nx, nu, n must be at least 1");
  if (m.nbx_a != std::max(1, m.nbx) || m.ng_a != std::max(1, m.ng) || m.ngc_a != std::max(1, m.ngc))
    bad("allocated sizes nbx_a, ng_a, ngc_a are not max(1, nbx / ng / ngc)");
  if (m.ngc > m.nx) bad("ng_cols exceeds nx");
  if (m.ngen < 0 || m.ngen > kMax || m.ngen_a != std::max(1, m.ngen))
    bad("general rows: ngen out of range or ngen_a is not max(1, ngen)");
  if (!(1 <= m.g_first && m.g_first <= m.g_last && m.g_last <= m.n)) bad("bad g_first..g_last");
  if (static_cast<int>(m.idxbx.size()) != m.nbx_a) bad("idxbx has the wrong length");
  for (int i = 0; i < m.nbx; ++i)
    if (m.idxbx[i] < 0 || m.idxbx[i] >= m.nx) bad("idxbx entry out of range");
}

template <class T>
std::vector<T> copy_of(const T* p, std::size_t n) {
  return p ? std::vector<T>(p, p + n) : std::vector<T>(n, T{});
}

}  // namespace

QpDims qp_dims_of(const lrti_qp_view& v) {
  QpDims m;
  m.nx = v.nx;
  m.nu = v.nu;
  m.n = v.n;
  m.nbx = v.nbx;
  m.nbx_a = v.nbx_a;
  m.ng = v.ng;
  m.ng_a = v.ng_a;
  m.ngc = v.ngc;
  m.ngc_a = v.ngc_a;
  m.g_first = v.g_first;
  m.g_last = v.g_last;
  m.ngen = v.ngen;
  m.ngen_a = v.ngen_a;
  m.idxbx.assign(static_cast<std::size_t>(m.nbx_a), 0);
  for (int i = 0; i < m.nbx; ++i) m.idxbx[i] = v.idxbx[i];
  return m;
}

RecordedQp record_from_views(const lrti_qp_view& data, const lrti_qp_view& warm) {
  RecordedQp qp;
  qp.dims = qp_dims_of(data);
  if (!(qp_dims_of(warm) == qp.dims))
    throw std::invalid_argument("record_from_views: the two views have different dimensions");
  // Data arrays from `data`, solution arrays from `warm`, in file order.
  const double* dsrc[] = {
      data.x0,      data.A,       data.B,       data.c,     data.Q,   data.S,    data.R,
      data.q,       data.r,       data.lbu,     data.ubu,   data.lbx, data.ubx,  data.D,
      data.d,       data.zl,      data.Zl,      warm.x,     warm.u,   warm.pi,   warm.lam_lbu,
      warm.lam_ubu, warm.lam_lbx, warm.lam_ubx, warm.lam_g, warm.s,   warm.lam_s};
  const unsigned char* bsrc[] = {data.mask_lbu, data.mask_ubu, data.mask_lbx, data.mask_ubx,
                                 data.mask_g};
  int di = 0, bi = 0;
  for_each_array(
      qp, [&](std::vector<double>& v, std::size_t n) { v = copy_of(dsrc[di++], n); },
      [&](std::vector<unsigned char>& v, std::size_t n) { v = copy_of(bsrc[bi++], n); });
  // The general rows: data from `data`, their multipliers and slacks from `warm`.
  const double* gsrc[] = {data.Cg,     data.Dg,     data.lg, data.ug, data.zl_gen, data.Zl_gen,
                          warm.lam_lg, warm.lam_ug, warm.sl, warm.su, warm.lam_sl, warm.lam_su};
  const unsigned char* gbsrc[] = {data.mask_lg, data.mask_ug, data.soft_gen};
  di = bi = 0;
  for_each_gen_array(
      qp, [&](std::vector<double>& v, std::size_t n) { v = copy_of(gsrc[di++], n); },
      [&](std::vector<unsigned char>& v, std::size_t n) { v = copy_of(gbsrc[bi++], n); });
  return qp;
}

void write_qp_record(const std::filesystem::path& file, const RecordedQp& qp) {
  check_dims(qp.dims, file.string());
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  const QpDims& m = qp.dims;
  const std::int32_t head[kHeaderInts] = {
      kVersion,        m.nx,     m.nu,    m.n,         m.nbx,
      m.nbx_a,         m.ng,     m.ng_a,  m.ngc,       m.ngc_a,
      m.g_first,       m.g_last, qp.warm, qp.max_iter, qp.recorded_status,
      qp.recorded_iter};
  const double tol[4] = {qp.tol_stat, qp.tol_eq, qp.tol_ineq, qp.tol_comp};
  out.write(kMagic, sizeof(kMagic));
  out.write(reinterpret_cast<const char*>(head), sizeof(head));
  out.write(reinterpret_cast<const char*>(tol), sizeof(tol));
  const std::int32_t gen[2] = {m.ngen, m.ngen_a};
  out.write(reinterpret_cast<const char*>(gen), sizeof(gen));
  for (int i = 0; i < m.nbx_a; ++i) {
    const std::int32_t v = m.idxbx[i];
    out.write(reinterpret_cast<const char*>(&v), sizeof(v));
  }
  for_each_array_v2(
      qp,
      [&](const std::vector<double>& v, std::size_t n) {
        if (v.size() != n) throw std::runtime_error(file.string() + ": array of wrong size");
        out.write(reinterpret_cast<const char*>(v.data()),
                  static_cast<std::streamsize>(n * sizeof(double)));
      },
      [&](const std::vector<unsigned char>& v, std::size_t n) {
        if (v.size() != n) throw std::runtime_error(file.string() + ": array of wrong size");
        out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n));
      });
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

RecordedQp read_qp_record(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(where + ": cannot open");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  auto take = [&](void* dst, std::size_t n) {
    if (bytes.size() - pos < n) throw std::runtime_error(where + ": truncated");
    std::memcpy(dst, bytes.data() + pos, n);
    pos += n;
  };
  char magic[8];
  take(magic, sizeof(magic));
  if (std::memcmp(magic, kMagic, sizeof(magic)) != 0)
    throw std::runtime_error(where + ": not a loong QP record (bad magic)");
  std::int32_t head[kHeaderInts];
  take(head, sizeof(head));
  const int version = head[0];
  if (version != 1 && version != kVersion)
    throw std::runtime_error(where + ": unsupported version " + std::to_string(head[0]));
  RecordedQp qp;
  QpDims& m = qp.dims;
  m.nx = head[1];
  m.nu = head[2];
  m.n = head[3];
  m.nbx = head[4];
  m.nbx_a = head[5];
  m.ng = head[6];
  m.ng_a = head[7];
  m.ngc = head[8];
  m.ngc_a = head[9];
  m.g_first = head[10];
  m.g_last = head[11];
  qp.warm = head[12];
  qp.max_iter = head[13];
  qp.recorded_status = head[14];
  qp.recorded_iter = head[15];
  double tol[4];
  take(tol, sizeof(tol));
  qp.tol_stat = tol[0];
  qp.tol_eq = tol[1];
  qp.tol_ineq = tol[2];
  qp.tol_comp = tol[3];
  if (version >= 2) {
    std::int32_t gen[2];
    take(gen, sizeof(gen));
    m.ngen = gen[0];
    m.ngen_a = gen[1];
  }
  if (m.nbx_a < 1 || m.nbx_a > 4096) throw std::runtime_error(where + ": bad nbx_a");
  m.idxbx.resize(static_cast<std::size_t>(m.nbx_a));
  for (int i = 0; i < m.nbx_a; ++i) {
    std::int32_t v;
    take(&v, sizeof(v));
    m.idxbx[i] = v;
  }
  check_dims(m, where);
  if (bytes.size() - pos != payload_bytes(qp, version)) {
    throw std::runtime_error(where + ": " + std::to_string(bytes.size() - pos) +
                             " bytes of arrays, the dimensions need " +
                             std::to_string(payload_bytes(qp, version)));
  }
  auto f = [&](std::vector<double>& v, std::size_t n) {
    v.resize(n);
    take(v.data(), n * sizeof(double));
  };
  auto g = [&](std::vector<unsigned char>& v, std::size_t n) {
    v.resize(n);
    take(v.data(), n);
  };
  if (version >= 2) {
    for_each_array_v2(qp, f, g);
  } else {
    for_each_array(qp, f, g);
    // No general rows in a version-1 file: every array sized for ngen = 0, all rows off.
    for_each_gen_array(
        qp, [](std::vector<double>& v, std::size_t n) { v.assign(n, 0.0); },
        [](std::vector<unsigned char>& v, std::size_t n) { v.assign(n, 0); });
  }
  return qp;
}

std::vector<std::filesystem::path> list_qp_records(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".lqp") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace loong::solver
