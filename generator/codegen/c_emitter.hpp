#pragma once
// C99 emitter: turns symbolic Functions into one C source + header pair.
//
// Calling convention of every emitted function `NAME`:
//
//   int NAME(const double* const* in, double* const* out, double* work);
//
//   in[i]   points to input i, column-major, all of its entries (NAME_IN<i>_SIZE doubles);
//   out[k]  points to output k's nonzeros in compressed-sparse-column order (NAME_OUT<k>_NNZ
//           doubles, pattern from NAME_sparsity_out(k)); out[k] == NULL skips that output;
//   work    caller-owned scratch of NAME_WORK_SIZE doubles (NULL allowed when it is 0).
//   Returns 0. Inputs are read before any output is written, so outputs may alias inputs.
//
// Each DAG node is computed once (common sub-expressions shared); nodes used once are inlined
// into their user, up to a bounded nesting depth. No heap, no recursion, no mutable globals, only
// <math.h>. Sparsity patterns are emitted as static const arrays.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "symbolic/function.hpp"

namespace loong::codegen {

struct CFunctionOptions {
  // Keep temporaries in the caller's work array (with slot reuse) instead of local variables:
  // bounded stack use for very large functions.
  bool work_array = false;
};

// Operation counts of a function's outputs.
struct OpCount {
  long long shared = 0;  // operations in the DAG (each common sub-expression once): what is emitted
  double tree = 0;       // operations if every output were written out as a tree (no sharing)
};

OpCount count_operations(const std::vector<sym::Expr>& roots);

struct CFunctionInfo {
  std::string name;
  std::vector<std::string> input_names, output_names;
  std::vector<int> input_sizes;
  std::vector<sym::Sparsity> output_sparsity;
  OpCount ops;
  int work_size = 0;
  int temporaries = 0;
};

class CModule {
 public:
  // `stem` names the files (stem.c, stem.h) and the include guard.
  explicit CModule(std::string stem);

  const CFunctionInfo& add(const sym::Function& f, const CFunctionOptions& options = {});
  // A function written by hand in C (e.g. a run-time composition of emitted functions) with the
  // same calling convention, header macros, sparsity accessor and metadata as an emitted one.
  // `definition` is the C text of `int NAME(in, out, work) {...}`; info gives its name, inputs,
  // output sparsities, work size and (for the record) operation count. Functions it calls must
  // have been added before it.
  const CFunctionInfo& add_handwritten(CFunctionInfo info, const std::string& definition);
  bool has(const std::string& name) const;

  std::string source() const;
  std::string header() const;
  nlohmann::json metadata() const;
  const std::vector<CFunctionInfo>& functions() const { return infos_; }

  // Writes stem.c, stem.h and stem.json into dir (created if missing), each atomically.
  void write(const std::filesystem::path& dir) const;

 private:
  void check_new_name(const std::string& name) const;
  std::string stem_;
  std::vector<CFunctionInfo> infos_;
  std::vector<std::string> bodies_;        // function definitions
  std::vector<std::string> declarations_;  // header text per function
};

// A C double literal that reads back to exactly v (finite v only).
std::string c_literal(double v);

}  // namespace loong::codegen
