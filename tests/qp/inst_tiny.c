/* Solver instance compiled with cfg_tiny.h, exposed as qp_tiny_instance(). */
#include "cfg_tiny.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "tiny"
#include "qp_instance_adapter.inc"
