/* The solver compiled at the real dimensions for the benchmark. */
#include "cfg_bench_real.h"
#include "ocp_qp.c"
