/* Solver instance compiled with cfg_sparse.h (A/B sparsity pattern), as qp_sparse_instance(). */
#include "cfg_sparse.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "sparse"
#include "qp_instance_adapter.inc"
