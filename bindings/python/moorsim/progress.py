"""Progress reports of long calls: System.simulate() and statics_sweep() take ``progress=``.

``progress`` is one of

- None (the default): a bar on stderr when stderr is a terminal, nothing otherwise (a script
  whose output goes to a file or a pipe, a test);
- False: nothing;
- True: the bar on stderr even when it is not a terminal;
- a callable: called as ``progress(fraction)`` with the fraction done, 0 to 1 (at most about ten
  times a second, and once with 1 at the end), e.g. to drive a notebook widget.

The bar is the CLI's: ``simulate [#########-----]  30%  2.1 s, 4.9 s left``, redrawn in place and
ended with a new line.
"""

import sys
import time

__all__ = ["ProgressBar", "resolve"]

_WIDTH = 30  # characters between the brackets
_INTERVAL = 0.1  # s between redraws, at most


def duration_text(seconds):
    """A duration for people: "8.2 s", "3 min 05 s", "2 h 07 min" (the CLI's spelling)."""
    seconds = max(0.0, float(seconds))
    if seconds < 59.95:
        return f"{seconds:.1f} s"
    whole = int(round(seconds))
    if whole < 3600:
        return f"{whole // 60} min {whole % 60:02d} s"
    return f"{whole // 3600} h {(whole % 3600) // 60:02d} min"


class ProgressBar:
    """A text progress bar with the elapsed and the estimated remaining time.

    Call it with the fraction done (0 to 1); it redraws at most every 0.1 s (always at 1) and ends
    its line at 1 or on close(). The time left is estimated from the rate since the first call
    with a fraction above 0.
    """

    def __init__(self, label, stream=None, clock=time.monotonic):
        self.label = label
        self.stream = sys.stderr if stream is None else stream
        self.clock = clock
        self.start = clock()
        self.last_draw = None
        self.rate_start = None  # (time, fraction) of the first call with fraction > 0
        self.width = 0
        self.closed = False

    def text(self, fraction, now):
        """The bar's text at ``fraction`` done at clock time ``now``."""
        fraction = min(max(float(fraction), 0.0), 1.0)
        filled = int(fraction * _WIDTH)
        text = (f"{self.label} [{'#' * filled}{'-' * (_WIDTH - filled)}] {100 * fraction:3.0f}%  "
                f"{now - self.start:.1f} s")
        if self.rate_start is not None and self.rate_start[1] < fraction < 1.0:
            t0, f0 = self.rate_start
            text += f", {duration_text((now - t0) / (fraction - f0) * (1.0 - fraction))} left"
        return text

    def __call__(self, fraction):
        if self.closed:
            return
        now = self.clock()
        if self.rate_start is None and fraction > 0.0:
            self.rate_start = (now, fraction)
        if self.last_draw is not None and fraction < 1.0 and now - self.last_draw < _INTERVAL:
            return
        text = self.text(fraction, now)
        self.last_draw = now
        pad = " " * max(0, self.width - len(text))
        self.width = len(text)
        self.stream.write(f"\r{text}{pad}")
        self.stream.flush()
        if fraction >= 1.0:
            self.close()

    def close(self):
        """Ends the bar's line (once; nothing when nothing was drawn)."""
        if not self.closed and self.last_draw is not None:
            self.stream.write("\n")
            self.stream.flush()
        self.closed = True


def _is_terminal(stream):
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


def resolve(progress, label):
    """The callable that reports progress for ``progress`` (see the module docstring), or None."""
    if progress is None:
        return ProgressBar(label) if _is_terminal(sys.stderr) else None
    if progress is False:
        return None
    if progress is True:
        return ProgressBar(label)
    if callable(progress):
        return progress
    raise TypeError(f"progress: expected None, True, False or a callable, got "
                    f"{type(progress).__name__}")

