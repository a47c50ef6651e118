#pragma once
// Stopping a run cleanly on a signal (SIGINT, SIGTERM): the handler only records the request
// (request_stop is async-signal-safe); the time stepper finishes the step it is taking, writes
// a checkpoint and throws Interrupted, so the run's folder says "interrupted" and a restart
// continues it.

#include <stdexcept>
#include <string>

namespace valvefsi::solver {

void request_stop(int signal);  // async-signal-safe
int stop_requested();           // the signal asked for, 0 for none
void clear_stop_request();

class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace valvefsi::solver
