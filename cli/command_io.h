#ifndef PLATEBIF_CLI_COMMAND_IO_H_
#define PLATEBIF_CLI_COMMAND_IO_H_

#include <ostream>

namespace platebif {

// Where a command writes: its report (`out`: the text or JSON a user reads or
// pipes on) and its messages and progress (`err`). The executable passes the
// process's std::cout and std::cerr (Process()); a sweep case or the Python
// module passes string streams of its own, so that commands run side by side
// in one process keep their outputs apart.
struct CommandIo {
  std::ostream& out;
  std::ostream& err;
  // `err` is a terminal: progress may rewrite a status line in place there.
  // Only the process's own stderr can be one.
  bool err_is_terminal = false;
  // Terminal width for status lines; 0 when unknown or not a terminal.
  int err_columns = 0;

  // std::cout and std::cerr, with stderr's terminal state and width.
  static CommandIo Process();
};

}  // namespace platebif

#endif  // PLATEBIF_CLI_COMMAND_IO_H_
