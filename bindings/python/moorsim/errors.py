"""The exceptions moorsim raises.

Every error from the library is a :class:`Error`; its message is the C++ library's message
unchanged. Bad input (a malformed deck, an out-of-range value, an array of the wrong shape) is an
:class:`InputError`, whose message starts with ``file:line:`` when the input came from a file or a
named string. A solver that cannot produce a usable result (a state that became non-finite) raises
:class:`SolverError`; an iterative solve that merely did not converge is not an exception but is
reported by the result's ``converged`` and ``message`` attributes.
"""

__all__ = ["Error", "InputError", "SolverError"]


class Error(Exception):
    """Base of every exception moorsim raises. ``str(error)`` is the library's message."""


class InputError(Error):
    """A malformed or inconsistent input: a deck, a value or an array argument.

    Attributes:
        file: the file (or the name given to ``System.from_string``) the error is in, or None.
        line: the 1-based line number in that file, or None when unknown.
        detail: the message without the ``file:line:`` prefix.
    """

    def __init__(self, message, file=None, line=None, detail=None):
        """The error with its full message and, when known, where it is and the bare message."""
        super().__init__(message)
        self.file = file
        self.line = line
        self.detail = message if detail is None else detail


class SolverError(Error):
    """A solver could not produce a usable result, e.g. the dynamic state became non-finite."""
