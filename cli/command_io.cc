#include "cli/command_io.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <iostream>

namespace platebif {

CommandIo CommandIo::Process() {
  CommandIo io{std::cout, std::cerr};
  io.err_is_terminal = isatty(STDERR_FILENO) == 1;
  winsize size{};
  if (io.err_is_terminal && ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) {
    io.err_columns = size.ws_col;
  }
  return io;
}

}  // namespace platebif
