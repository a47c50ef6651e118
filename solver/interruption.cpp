#include "solver/interruption.hpp"

#include <csignal>

namespace valvefsi::solver {
namespace {
volatile std::sig_atomic_t requested = 0;
}  // namespace

void request_stop(int signal) { requested = signal; }
int stop_requested() { return requested; }
void clear_stop_request() { requested = 0; }

}  // namespace valvefsi::solver
