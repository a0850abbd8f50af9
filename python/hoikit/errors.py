"""hoikit's errors as Python exceptions.

Every hoikit::Error raised by the C++ code arrives as one of these, by its exit-code
category (DESIGN.md "Errors"): the message is the CLI's one line ("file:line: field:
what (hint: ...)"), and the parts are attributes.
"""


class Error(RuntimeError):
    """A hoikit::Error: what went wrong, where (file, line, field) and what to do."""

    exit_code = 1

    def __init__(self, text, message="", file="", line=0, field="", hint=""):
        super().__init__(text)
        self.message = message or text  # what went wrong, without the location
        self.file = file  # path of the file read or written ("" when none)
        self.line = line  # 1-based line number, 0 when not applicable
        self.field = field  # column, key or option name ("" when none)
        self.hint = hint  # what to do ("" when none)


class InternalError(Error):
    """A bug in hoikit (CLI exit code 1)."""

    exit_code = 1


class UsageError(Error, ValueError):
    """An option out of range (CLI exit code 2); `field` names the keyword argument."""

    exit_code = 2


class BadInputError(Error, ValueError):
    """Missing, malformed or contradictory input data (CLI exit code 3)."""

    exit_code = 3


class IoError(Error):
    """A file, device or serial-port failure (CLI exit code 4)."""

    exit_code = 4
