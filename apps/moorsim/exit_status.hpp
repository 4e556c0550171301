// moorsim CLI: exit statuses (docs/user-guide.md, "Exit status").
#pragma once

namespace moorsim::cli {

/// What the tool's exit status means. Every subcommand uses these.
enum ExitStatus : int {
  kExitSuccess = 0,        ///< the command ran and (for solvers) converged
  kExitInternalError = 1,  ///< an unexpected error: a bug or the system failing (message on stderr)
  kExitBadInput = 2,       ///< bad command line, unreadable or invalid deck, invalid option value
  kExitNoConvergence = 3,  ///< a solver did not converge or could not produce a usable result
};

}  // namespace moorsim::cli
