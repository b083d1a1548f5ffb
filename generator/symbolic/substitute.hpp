#pragma once
// Symbolic substitution: the expressions `exprs` with every symbol of `symbols` replaced by the
// expression at the same position of `replacements`.
//
// Walks the DAG once in id order (ids are a topological order, so every child is rebuilt before
// its parent), memoised per node and without recursion, so deep graphs such as the RK4 stages of
// the quadrotor cannot overflow the stack. Rebuilt nodes go through the ordinary constructors:
// constant folding and the algebraic identities apply to the substituted graph as well.
#include "symbolic/matrix.hpp"

namespace loong::sym {

// `symbols` must hold distinct symbols and have as many entries as `replacements` (shapes may
// differ; both are read column-major). Throws sym::SymbolicError naming what is wrong.
sym::Mat substitute(const sym::Mat& exprs, const sym::Mat& symbols, const sym::Mat& replacements);

}  // namespace loong::sym
