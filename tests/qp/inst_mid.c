/* Solver instance compiled with cfg_mid.h, exposed as qp_mid_instance(). */
#include "cfg_mid.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "mid"
#include "qp_instance_adapter.inc"
