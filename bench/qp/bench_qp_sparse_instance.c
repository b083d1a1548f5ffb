/* The solver compiled at the real dimensions with the quadrotor A/B sparsity pattern. */
#include "cfg_bench_sparse.h"
#include "ocp_qp.c"
