/* Solver instance compiled with cfg_real.h, exposed as qp_real_instance(). */
#include "cfg_real.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "real"
#include "qp_instance_adapter.inc"
