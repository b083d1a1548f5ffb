/* Solver instance compiled with cfg_small.h, exposed as qp_small_instance(). */
#include "cfg_small.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "small"
#include "qp_instance_adapter.inc"
