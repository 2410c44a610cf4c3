#include "stop_signals.hpp"

namespace bench_mpi::cli {
namespace {

constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGUSR1};
volatile std::sig_atomic_t firstSignal = 0;
struct sigaction previous[3];

extern "C" void rememberSignal(int number) {
    if (firstSignal == 0) firstSignal = number;
}

}  // namespace

StopSignals::StopSignals() {
    firstSignal = 0;
    struct sigaction action {};
    action.sa_handler = rememberSignal;
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &action, &previous[i]);
}

StopSignals::~StopSignals() {
    for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &previous[i], nullptr);
}

bool StopSignals::received() const { return firstSignal != 0; }
int StopSignals::signal() const { return firstSignal; }

void ignoreStopSignals() {
    for (int number : kStopSignals) std::signal(number, SIG_IGN);
}

}  // namespace bench_mpi::cli
