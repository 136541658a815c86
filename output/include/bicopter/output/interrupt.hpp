// bicopter/output/interrupt.hpp — SIGINT, SIGTERM and SIGHUP stop a command cleanly.
//
// stop_on_signals() blocks the three signals in the calling thread (and so in every thread it
// starts afterwards) and hands them to one watcher thread. On a signal the watcher waits for a
// commit in progress to finish, stops the running tools (SIGKILL), removes every temporary
// output, says so on stderr and exits with 128 + the signal number (130, 143, 129). The
// previous outputs are left as they were. Call it first thing in a command that writes, before
// any thread starts; commands with their own signal handling (`bicopter rig`) do not call it.
#ifndef BICOPTER_OUTPUT_INTERRUPT_HPP
#define BICOPTER_OUTPUT_INTERRUPT_HPP

namespace bicopter::output {

void stop_on_signals();

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_INTERRUPT_HPP
