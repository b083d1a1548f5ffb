/* Solver instance compiled with cfg_fewer.h, exposed as qp_fewer_instance(). */
#include "cfg_fewer.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "fewer"
#include "qp_instance_adapter.inc"
