#include "codegen/c_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace loong::codegen {
namespace {

using sym::Expr;
using sym::Op;

// Nesting depth beyond which an inlined sub-expression gets a name of its own: keeps emitted
// expressions far below C99's limit of 63 nested parentheses and readable.
constexpr int kMaxInlineDepth = 12;

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// Names of <math.h> and other C library functions an emitted function must not take.
bool clashes_with_libc(const std::string& s) {
  static const char* const reserved[] = {
      "sin",  "cos",    "tan",  "asin",   "acos",   "atan",   "atan2", "sinh", "cosh",
      "tanh", "exp",    "exp2", "log",    "log2",   "log10",  "pow",   "sqrt", "cbrt",
      "fabs", "abs",    "fmin", "fmax",   "floor",  "ceil",   "round", "fmod", "hypot",
      "main", "malloc", "free", "memcpy", "memset", "printf", "exit"};
  for (const char* r : reserved)
    if (s == r) return true;
  return false;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool small_int_power(const Expr& e) {
  if (e.op() != Op::PowInt) return false;
  int n = e.int_exponent();
  return n >= -4 && n <= 4;
}

// Everything the emitter decides about one function before printing it.
class FunctionPlan {
 public:
  FunctionPlan(const sym::Function& f, bool work_array) : f_(f), work_array_(work_array) {
    for (int k = 0; k < static_cast<int>(f.outputs().size()); ++k) {
      outputs_.push_back(f.output_nonzeros(k));
      roots_.insert(roots_.end(), outputs_.back().begin(), outputs_.back().end());
    }
    order_ = sym::reachable(roots_);
    for (int i = 0; i < static_cast<int>(f.inputs().size()); ++i) {
      const sym::Mat& s = f.inputs()[i].symbols;
      for (int k = 0; k < s.size(); ++k) input_of_[s[k].id()] = {i, k};
    }
    decide_names();
    if (work_array_) allocate_slots();
  }

  std::string body(const std::string& name) const {
    std::string s;
    s += fmt::format(
        "int {}(const double* const* LOONG_RESTRICT in, double* const* LOONG_RESTRICT out, double* "
        "LOONG_RESTRICT work) {{\n",
        name);
    // Inputs are copied to locals first: later output writes may alias them.
    std::vector<std::uint32_t> used_inputs;
    for (std::uint32_t id : order_)
      if (Expr::from_id(id).is_symbol()) used_inputs.push_back(id);
    std::sort(used_inputs.begin(), used_inputs.end(),
              [&](std::uint32_t a, std::uint32_t b) { return input_of_.at(a) < input_of_.at(b); });
    for (std::uint32_t id : used_inputs) {
      auto [i, k] = input_of_.at(id);
      s += fmt::format("  const double {} = in[{}][{}];\n", symbol_name(id), i, k);
    }
    s += "  (void)in;\n  (void)out;\n  (void)work;\n";
    for (std::uint32_t id : named_) {
      if (work_array_) {
        s += fmt::format("  work[{}] = {};\n", slot_.at(id), render_definition(id));
      } else {
        s += fmt::format("  const double t{} = {};\n", local_.at(id), render_definition(id));
      }
    }
    for (std::size_t k = 0; k < outputs_.size(); ++k) {
      if (outputs_[k].empty()) continue;
      s += fmt::format("  if (out[{}]) {{\n", k);
      for (std::size_t j = 0; j < outputs_[k].size(); ++j) {
        s += fmt::format("    out[{}][{}] = {};\n", k, j, render(outputs_[k][j].id()));
      }
      s += "  }\n";
    }
    s += "  return 0;\n}\n";
    return s;
  }

  int work_size() const { return work_size_; }
  int temporaries() const { return static_cast<int>(named_.size()); }
  const std::vector<Expr>& roots() const { return roots_; }

 private:
  void decide_names() {
    std::unordered_map<std::uint32_t, int> refs;
    for (std::uint32_t id : order_) {
      Expr n = Expr::from_id(id);
      if (n.is_symbol() && !input_of_.count(id)) {
        throw sym::SymbolicError(
            fmt::format("emit {}: symbol '{}' is used but is not an input", f_.name(), n.name()));
      }
      for (int a = 0; a < n.arity(); ++a) ++refs[n.arg(a).id()];
    }
    for (const Expr& r : roots_) ++refs[r.id()];
    std::unordered_map<std::uint32_t, int> depth;
    std::unordered_set<std::uint32_t> named;
    for (std::uint32_t id : order_) {
      Expr n = Expr::from_id(id);
      if (n.arity() == 0) continue;
      if (small_int_power(n) && n.arg(0).arity() > 0) {
        // x*x*x repeats its argument: the argument must be a name, not an expression.
        std::uint32_t a = n.arg(0).id();
        if (named.insert(a).second) depth[a] = 0;
      }
      int d = 1;
      for (int a = 0; a < n.arity(); ++a) {
        std::uint32_t c = n.arg(a).id();
        if (!named.count(c)) d = std::max(d, 1 + depth[c]);
      }
      depth[id] = d;
      if (refs[id] > 1 || d > kMaxInlineDepth) {
        named.insert(id);
        depth[id] = 0;
      }
    }
    for (std::uint32_t id : order_)
      if (named.count(id)) {
        local_[id] = static_cast<int>(named_.size());  // names independent of pool history
        named_.push_back(id);                          // topological order
      }
    named_set_ = std::move(named);
  }

  // Work-array slots with reuse: a slot is free once the last statement reading it has run.
  void allocate_slots() {
    std::unordered_map<std::uint32_t, std::size_t> last_use;
    const std::size_t end = named_.size();
    for (std::size_t m = 0; m < named_.size(); ++m) {
      std::vector<std::uint32_t> refs;
      collect_named_refs(named_[m], true, refs);
      for (std::uint32_t r : refs) last_use[r] = std::max(last_use[r], m);
    }
    for (const Expr& r : roots_) {
      std::vector<std::uint32_t> refs;
      collect_named_refs(r.id(), false, refs);
      for (std::uint32_t x : refs) last_use[x] = end;
    }
    std::vector<int> free_slots;
    std::multimap<std::size_t, int> busy;  // last use -> slot
    for (std::size_t m = 0; m < named_.size(); ++m) {
      while (!busy.empty() && busy.begin()->first < m) {
        free_slots.push_back(busy.begin()->second);
        busy.erase(busy.begin());
      }
      int slot;
      if (free_slots.empty()) {
        slot = work_size_++;
      } else {
        slot = free_slots.back();
        free_slots.pop_back();
      }
      slot_[named_[m]] = slot;
      busy.emplace(last_use.count(named_[m]) ? last_use[named_[m]] : m, slot);
    }
  }

  // Named nodes read by the statement defining `id` (definition = true) or by an output
  // expression `id`.
  void collect_named_refs(std::uint32_t id, bool definition,
                          std::vector<std::uint32_t>& refs) const {
    Expr n = Expr::from_id(id);
    if (!definition && named_set_.count(id)) {
      refs.push_back(id);
      return;
    }
    for (int a = 0; a < n.arity(); ++a) collect_named_refs(n.arg(a).id(), false, refs);
  }

  std::string symbol_name(std::uint32_t id) const {
    auto [i, k] = input_of_.at(id);
    return fmt::format("in{}_{}", i, k);
  }

  std::string render(std::uint32_t id) const {
    Expr n = Expr::from_id(id);
    if (n.is_const()) return c_literal(n.value());
    if (n.is_symbol()) return symbol_name(id);
    if (named_set_.count(id))
      return work_array_ ? fmt::format("work[{}]", slot_.at(id))
                         : fmt::format("t{}", local_.at(id));
    return render_definition(id);
  }

  std::string render_definition(std::uint32_t id) const {
    Expr n = Expr::from_id(id);
    auto a = [&] { return render(n.arg(0).id()); };
    auto b = [&] { return render(n.arg(1).id()); };
    switch (n.op()) {
      case Op::Add:
        return fmt::format("({} + {})", a(), b());
      case Op::Sub:
        return fmt::format("({} - {})", a(), b());
      case Op::Mul:
        return fmt::format("({} * {})", a(), b());
      case Op::Div:
        return fmt::format("({} / {})", a(), b());
      case Op::Neg:
        return fmt::format("(-{})", a());
      case Op::Sqrt:
        return fmt::format("sqrt({})", a());
      case Op::Sin:
        return fmt::format("sin({})", a());
      case Op::Cos:
        return fmt::format("cos({})", a());
      case Op::Tan:
        return fmt::format("tan({})", a());
      case Op::Atan2:
        return fmt::format("atan2({}, {})", a(), b());
      case Op::Exp:
        return fmt::format("exp({})", a());
      case Op::Log:
        return fmt::format("log({})", a());
      case Op::Pow:
        return fmt::format("pow({}, {})", a(), b());
      case Op::PowInt: {
        int e = n.int_exponent();
        if (!small_int_power(n)) return fmt::format("pow({}, {})", a(), c_literal(e));
        std::string x = a(), p = x;
        for (int i = 1; i < std::abs(e); ++i) p = fmt::format("{} * {}", p, x);
        return e < 0 ? fmt::format("(1.0 / ({}))", p) : fmt::format("({})", p);
      }
      case Op::Abs:
        return fmt::format("fabs({})", a());
      case Op::Min:
        return fmt::format("fmin({}, {})", a(), b());
      case Op::Max:
        return fmt::format("fmax({}, {})", a(), b());
      case Op::Lt:
        return fmt::format("(({} < {}) ? 1.0 : 0.0)", a(), b());
      case Op::Le:
        return fmt::format("(({} <= {}) ? 1.0 : 0.0)", a(), b());
      case Op::Eq:
        return fmt::format("(({} == {}) ? 1.0 : 0.0)", a(), b());
      case Op::Select:
        return fmt::format("(({} != 0.0) ? {} : {})", a(), b(), render(n.arg(2).id()));
      case Op::Const:
      case Op::Symbol:
        break;
    }
    throw sym::SymbolicError(fmt::format("emit: cannot print {}", sym::op_name(n.op())));
  }

  const sym::Function& f_;
  bool work_array_;
  std::vector<std::vector<Expr>> outputs_;
  std::vector<Expr> roots_;
  std::vector<std::uint32_t> order_;
  std::unordered_map<std::uint32_t, std::pair<int, int>> input_of_;
  std::vector<std::uint32_t> named_;
  std::unordered_set<std::uint32_t> named_set_;
  std::unordered_map<std::uint32_t, int> slot_;
  std::unordered_map<std::uint32_t, int> local_;
  int work_size_ = 0;
};

std::string int_array(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", v[i]);
  return s;
}

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    out << text;
    if (!out.flush()) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

std::string c_literal(double v) {
  if (!std::isfinite(v))
    throw sym::SymbolicError(fmt::format("emit: constant {} is not finite", v));
  std::string s = fmt::format("{}", v);  // shortest representation that reads back exactly
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  if (v < 0 || (v == 0.0 && std::signbit(v))) s = "(" + s + ")";
  return s;
}

OpCount count_operations(const std::vector<Expr>& roots) {
  OpCount c;
  std::vector<std::uint32_t> order = sym::reachable(roots);
  std::unordered_map<std::uint32_t, double> tree;  // operations in the tree below each node
  for (std::uint32_t id : order) {
    Expr n = Expr::from_id(id);
    if (n.arity() == 0) {
      tree[id] = 0;
      continue;
    }
    ++c.shared;
    double t = 1;
    for (int a = 0; a < n.arity(); ++a) t += tree[n.arg(a).id()];
    tree[id] = t;
  }
  for (const Expr& r : roots) c.tree += tree[r.id()];
  return c;
}

namespace {

// Header text of one function: its sizes as macros, the prototype and its sparsity accessor.
std::string declaration(const CFunctionInfo& info) {
  const std::string N = upper(info.name);
  const std::size_t n_in = info.input_names.size(), n_out = info.output_names.size();
  std::string decl =
      fmt::format("/* {}: {} inputs, {} outputs; {} operations ({} without sharing). */\n",
                  info.name, n_in, n_out, info.ops.shared, info.ops.tree);
  decl += fmt::format("#define {}_N_IN {}\n#define {}_N_OUT {}\n#define {}_WORK_SIZE {}\n", N, n_in,
                      N, n_out, N, std::max(info.work_size, 0));
  for (std::size_t i = 0; i < n_in; ++i) {
    decl += fmt::format("#define {}_IN{}_SIZE {} /* {} */\n", N, i, info.input_sizes[i],
                        info.input_names[i]);
  }
  for (std::size_t k = 0; k < n_out; ++k) {
    const auto& sp = info.output_sparsity[k];
    decl += fmt::format("#define {}_OUT{}_NNZ {} /* {}: {}x{} */\n", N, k, sp.nnz(),
                        info.output_names[k], sp.rows, sp.cols);
  }
  decl += fmt::format(
      "int {}(const double* const* LOONG_RESTRICT in, double* const* LOONG_RESTRICT out, double* "
      "LOONG_RESTRICT work);\n",
      info.name);
  decl += fmt::format(
      "/* Sparsity of output k: {{rows, cols, colptr[cols + 1], rowind[nnz]}} (CSC); NULL if k is "
      "out of range. */\n"
      "const int* {}_sparsity_out(int k);\n",
      info.name);
  return decl;
}

// The banner, the static sparsity arrays and NAME_sparsity_out of one function.
std::string sparsity_definitions(const CFunctionInfo& info) {
  std::string body = fmt::format("/* ---- {} ---- */\n", info.name);
  for (std::size_t k = 0; k < info.output_sparsity.size(); ++k) {
    const auto& sp = info.output_sparsity[k];
    std::vector<int> v{sp.rows, sp.cols};
    v.insert(v.end(), sp.colptr.begin(), sp.colptr.end());
    v.insert(v.end(), sp.rowind.begin(), sp.rowind.end());
    body += fmt::format("static const int {}_sp{}[{}] = {{{}}};\n", info.name, k, v.size(),
                        int_array(v));
  }
  body += fmt::format("const int* {}_sparsity_out(int k) {{\n", info.name);
  body += "  switch (k) {\n";
  for (std::size_t k = 0; k < info.output_sparsity.size(); ++k)
    body += fmt::format("    case {}: return {}_sp{};\n", k, info.name, k);
  body += "    default: return 0;\n  }\n}\n";
  return body;
}

}  // namespace

CModule::CModule(std::string stem) : stem_(std::move(stem)) {
  if (!is_c_identifier(stem_))
    throw sym::SymbolicError(fmt::format("emit: module name '{}' is not a C identifier", stem_));
}

void CModule::check_new_name(const std::string& name) const {
  if (!is_c_identifier(name))
    throw sym::SymbolicError(fmt::format("emit: function name '{}' is not a C identifier", name));
  if (clashes_with_libc(name))
    throw sym::SymbolicError(
        fmt::format("emit: function name '{}' clashes with the C library", name));
  if (has(name)) throw sym::SymbolicError(fmt::format("emit: function '{}' added twice", name));
}

bool CModule::has(const std::string& name) const {
  return std::any_of(infos_.begin(), infos_.end(),
                     [&](const CFunctionInfo& i) { return i.name == name; });
}

const CFunctionInfo& CModule::add(const sym::Function& f, const CFunctionOptions& options) {
  check_new_name(f.name());
  FunctionPlan plan(f, options.work_array);
  CFunctionInfo info;
  info.name = f.name();
  for (const auto& in : f.inputs()) {
    info.input_names.push_back(in.name);
    info.input_sizes.push_back(in.symbols.size());
  }
  for (const auto& out : f.outputs()) {
    info.output_names.push_back(out.name);
    info.output_sparsity.push_back(out.sparsity);
  }
  info.ops = count_operations(plan.roots());
  info.work_size = plan.work_size();
  info.temporaries = plan.temporaries();

  declarations_.push_back(declaration(info));
  std::string body = sparsity_definitions(info);
  body += plan.body(f.name());
  bodies_.push_back(body);
  infos_.push_back(info);
  return infos_.back();
}

const CFunctionInfo& CModule::add_handwritten(CFunctionInfo info, const std::string& definition) {
  check_new_name(info.name);
  if (info.input_names.size() != info.input_sizes.size() ||
      info.output_names.size() != info.output_sparsity.size()) {
    throw sym::SymbolicError(
        fmt::format("emit: function '{}' has names and sizes of different lengths", info.name));
  }
  declarations_.push_back(declaration(info));
  bodies_.push_back(sparsity_definitions(info) + definition);
  infos_.push_back(std::move(info));
  return infos_.back();
}

std::string CModule::header() const {
  const std::string guard = upper(stem_) + "_H";
  std::string s = fmt::format(
      "/* {}.h: generated by loong; do not edit. C99, no heap, no globals.\n"
      " * Calling convention: int f(const double* const* in, double* const* out, double* work)\n"
      " * in[i]: input i (column-major); out[k]: nonzeros of output k in CSC order, NULL skips "
      "it;\n"
      " * work: NAME_WORK_SIZE doubles of caller-owned scratch (may be NULL when that is 0). */\n"
      "#ifndef {}\n#define {}\n\n"
      "#if defined(__FAST_MATH__)\n#error \"generated by loong for IEEE arithmetic: do not compile "
      "with "
      "-ffast-math (it drops the NaN/Inf checks and reorders the sums the tests hold "
      "to)\"\n#endif\n\n"
      "#ifndef LOONG_RESTRICT\n#ifdef __cplusplus\n#define "
      "LOONG_RESTRICT __restrict\n#else\n#define LOONG_RESTRICT restrict\n#endif\n#endif\n\n#ifdef "
      "__cplusplus\nextern \"C\" {{\n#endif\n\n",
      stem_, guard, guard);
  for (const auto& d : declarations_) s += d + "\n";
  s += "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
  return s;
}

std::string CModule::source() const {
  std::string s = fmt::format(
      "/* {}.c: generated by loong; do not edit. */\n#include <math.h>\n\n#include \"{}.h\"\n\n",
      stem_, stem_);
  for (const auto& b : bodies_) s += b + "\n";
  return s;
}

nlohmann::json CModule::metadata() const {
  nlohmann::json j;
  j["module"] = stem_;
  for (const auto& f : infos_) {
    nlohmann::json fj;
    fj["name"] = f.name;
    fj["operations"] = f.ops.shared;
    fj["operations_without_sharing"] = f.ops.tree;
    fj["temporaries"] = f.temporaries;
    fj["work_size"] = f.work_size;
    for (std::size_t i = 0; i < f.input_names.size(); ++i)
      fj["inputs"].push_back({{"name", f.input_names[i]}, {"size", f.input_sizes[i]}});
    for (std::size_t k = 0; k < f.output_names.size(); ++k) {
      const auto& sp = f.output_sparsity[k];
      fj["outputs"].push_back({{"name", f.output_names[k]},
                               {"rows", sp.rows},
                               {"cols", sp.cols},
                               {"nnz", sp.nnz()},
                               {"colptr", sp.colptr},
                               {"rowind", sp.rowind}});
    }
    j["functions"].push_back(fj);
  }
  return j;
}

void CModule::write(const std::filesystem::path& dir) const {
  std::filesystem::create_directories(dir);
  write_atomically(dir / (stem_ + ".h"), header());
  write_atomically(dir / (stem_ + ".c"), source());
  write_atomically(dir / (stem_ + ".json"), metadata().dump(2) + "\n");
}

}  // namespace loong::codegen
