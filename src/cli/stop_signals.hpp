#pragma once
// SIGTERM, SIGINT and SIGUSR1 (what batch schedulers and mpirun send before they kill a job,
// and Ctrl-C) ask the master to stop: hand out no more tasks, store what arrives, write the
// logs. Workers ignore them and leave the decision to the master.

#include <csignal>

namespace bench_mpi::cli {

// Catches the stop signals while it lives (the previous handlers come back after).
class StopSignals {
  public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    bool received() const;
    int signal() const;  // the first one received, 0 if none
};

// For worker ranks: the stop signals do nothing.
void ignoreStopSignals();

}  // namespace bench_mpi::cli
