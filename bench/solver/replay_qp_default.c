/* The QP template (templates/qp/ocp_qp.c, as the source tree has it now) instantiated with the
 * dimensions and sparsity of the checked-in default airframe (generated/loong_default), under its
 * own prefix replay_qp_: what bench_qp_replay solves the recorded QPs with. */
#include "loong_default_config.h"
#undef LQP_FN
#define LQP_FN(name) replay_qp_##name
#include "ocp_qp.c"
