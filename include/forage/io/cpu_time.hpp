#pragma once
// CPU time, as a run reports it (summary.json's and runs.csv's cpu_seconds): the calling
// thread's, for one run among others (the bench's workers, Python threads), or the process's,
// for a run on several threads of its own (forage run --threads).

#include <ctime>

namespace forage::io {

/// The time clock has counted [s].
inline double clock_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of the calling thread [s], whatever the other threads do.
inline double thread_cpu_seconds() { return clock_seconds(CLOCK_THREAD_CPUTIME_ID); }

/// CPU time of this process [s], all its threads, whatever else the machine is doing.
inline double process_cpu_seconds() { return clock_seconds(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace forage::io
