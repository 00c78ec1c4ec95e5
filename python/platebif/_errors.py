"""What a platebif command's exit code becomes in Python (docs/exit_codes.md)."""


class Error(Exception):
    """Any failure of a platebif command; `exit_code` and `messages` (its stderr) say which."""

    def __init__(self, message, exit_code=None, messages=""):
        super().__init__(message)
        self.exit_code = exit_code
        self.messages = messages


class UsageError(Error, ValueError):
    """Bad input (exit code 2): the text is the command's own message, naming the option, the value
    and what is allowed."""


class NumericalError(Error, RuntimeError):
    """A numerical failure that produced no usable result (exit code 3)."""


class CommandError(Error, RuntimeError):
    """The environment (exit code 1): an output that cannot be written, an internal error."""


class PlatebifWarning(UserWarning):
    """A `warning:` line of a command: a result that did not reach its tolerance, branches that ended early."""
