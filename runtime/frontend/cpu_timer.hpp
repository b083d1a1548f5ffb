// Thread CPU time, for per-module timings on a shared machine (wall time includes preemption).
#pragma once

namespace loong::frontend {

// CPU time consumed by the calling thread [ms].
double thread_cpu_ms();

}  // namespace loong::frontend
