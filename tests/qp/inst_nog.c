/* Solver instance compiled with cfg_nog.h, exposed as qp_nog_instance(). */
#include "cfg_nog.h"
#include "ocp_qp.c"
#define LQP_INSTANCE_NAME "nog"
#include "qp_instance_adapter.inc"
