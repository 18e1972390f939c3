#pragma once
// CPU time, as a run reports it (summary.json's and runs.csv's cpu_seconds): the calling
// thread's, for one run among others (the bench's workers, Python threads), or the process's,
// for a run on several threads of its own (forage run --threads).

#include <ctime>

namespace forage::io {

/// CPU time of the calling thread [s], whatever the other threads do.
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of this process [s], all its threads, whatever else the machine is doing.
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace forage::io
