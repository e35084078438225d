#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a long command: the first one asks the command to stop at the next
// safe point (for evolve: after the current generation, with its checkpoint written); a second one
// restores the default action and re-raises, ending the process at once.
namespace snakebot::cli {

class StopSignal {
 public:
  StopSignal();   // installs the handlers
  ~StopSignal();  // restores the previous ones
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  bool requested() const;
};

}  // namespace snakebot::cli
