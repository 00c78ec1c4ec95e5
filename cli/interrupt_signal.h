#ifndef PLATEBIF_CLI_INTERRUPT_SIGNAL_H_
#define PLATEBIF_CLI_INTERRUPT_SIGNAL_H_

#include <functional>

namespace platebif {

// SIGINT and SIGTERM as a request to stop at the next safe point: while an
// InterruptSignal lives, the first such signal only sets a flag that the
// long computations poll (PseudoArclength::Options::interrupt_requested and
// the like) and that the command turns into its "interrupted" result and exit
// code 130. A second signal is not waited for: it restores the default action
// and re-raises, so an impatient user's second Ctrl-C always ends the process
// (output stays complete or absent: every file is renamed into place whole).
//
// The flag is process-wide by necessity (a signal handler can reach nothing
// else). main() holds one for the whole run, so a signal in a phase that
// cannot stop (a direct eigensolve, the final write) is kept and honoured
// right after it; a command's own InterruptSignal nests inside (the flag is
// kept), and the outermost restores the previous handlers on destruction.
class InterruptSignal {
 public:
  InterruptSignal();
  ~InterruptSignal();
  InterruptSignal(const InterruptSignal&) = delete;
  InterruptSignal& operator=(const InterruptSignal&) = delete;

  // True once SIGINT or SIGTERM arrived.
  bool Requested() const;
  // The signal that arrived (SIGINT, SIGTERM), 0 if none.
  int Signal() const;
  // "SIGINT" / "SIGTERM".
  const char* SignalName() const;
  // For the options of the computations: polls Requested().
  std::function<bool()> Poll() const;

  // The flag, for code that holds no InterruptSignal (false if none is installed).
  static bool Pending();
  // Pending() as an InterruptPoll for the computations (core/run_status.h),
  // with the test seam "poll": the first poll signals.
  static std::function<bool()> PendingPoll();
  // The same with the test seam `phase` instead ("newton": the first poll
  // inside a Newton iteration of the continuation, KinsolNewton's callbacks;
  // "step": the first poll of the continuation's steps, which their points'
  // stability analyses poll too). "phase:K" signals at the poll's K-th call.
  static std::function<bool()> PendingPollIn(const char* phase);
  static const char* PendingName();

  // A test seam: if the environment variable PLATEBIF_TEST_SIGNAL_IN equals
  // `phase` ("direct", "shapes", "analysis": after trace's continuation,
  // "write", "locus", "converge", "plot", "poll":
  // the first poll of a long computation's loops, "newton", "step": see
  // PendingPollIn; "assembly", "characters", "shapes": a K_T assembly's,
  // PlateModel::Hessian), the process sends itself
  // SIGTERM here, as if the signal arrived at that moment.
  static void SignalHereIfTesting(const char* phase);
  // The same for the `call`-th call of a poll: PLATEBIF_TEST_SIGNAL_IN =
  // "phase:K" (or "phase", K = 1) signals when call == K.
  static void SignalAtCallIfTesting(const char* phase, int call);
};

}  // namespace platebif

#endif  // PLATEBIF_CLI_INTERRUPT_SIGNAL_H_
