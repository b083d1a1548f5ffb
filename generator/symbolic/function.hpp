#pragma once
// A Function groups symbols into named inputs (x, u, p, ...) and expressions into named outputs,
// each output with a sparsity pattern. It is what the interpreter evaluates and the C emitter
// turns into one C function.
#include <string>
#include <vector>

#include "symbolic/matrix.hpp"
#include "symbolic/sparsity.hpp"

namespace loong::sym {

struct Input {
  std::string name;
  Mat symbols;  // every element a distinct symbol
};

struct Output {
  std::string name;
  Mat value;
  Sparsity sparsity;  // which entries are written; all others are structural zeros
};

class Function {
 public:
  explicit Function(std::string name);

  // Inputs must be matrices of distinct symbols, used by no other input.
  Function& input(const std::string& name, const Mat& symbols);
  // The sparsity is the structural one: entries that are not the constant 0.
  Function& output(const std::string& name, const Mat& value);
  // Dense output (every entry written, zeros included).
  Function& output_dense(const std::string& name, const Mat& value);
  // Output with only the lower triangle written (symmetric matrices such as Hessians).
  Function& output_lower(const std::string& name, const Mat& value);

  const std::string& name() const { return name_; }
  const std::vector<Input>& inputs() const { return inputs_; }
  const std::vector<Output>& outputs() const { return outputs_; }

  // The expressions written to output i, in the order of its sparsity (CSC order).
  std::vector<Expr> output_nonzeros(int i) const;

 private:
  void check_name(const std::string& name, const char* what) const;
  std::string name_;
  std::vector<Input> inputs_;
  std::vector<Output> outputs_;
};

}  // namespace loong::sym
