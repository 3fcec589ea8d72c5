#pragma once
// The errors of bad input: a case file, a checkpoint, a data file, a table
// that granref reads and refuses. Each names the file, the field (key, line,
// column) and what is accepted; the program exits with code 2 on any of them
// (README "Exit codes"). A run that goes unstable is an InstabilityError
// (thrown by the integrator's guard, integrate/velocity_verlet.hpp; code 3);
// a file that cannot be written an IoError (4); a run stopped by a signal
// Interrupted (5); anything else that stops a command a failure (1).
#include <stdexcept>
#include <string>

namespace granref {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A flag or an argument out of its accepted set (a type a data file does not
// have, an unknown case name): the flag and what is accepted.
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

// A data file or table granref reads and refuses (a LAMMPS data file or dump,
// a plate series, a TSV table): the file, the line and the reason.
class DataFileError : public InputError {
 public:
  using InputError::InputError;
};

// A file or folder granref could not write (or read back whole, resuming):
// the path and the system's reason. Exit code 4.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run stopped by a signal (SIGINT, SIGTERM) at a resumable point: the
// command that resumes it. Exit code 5.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that went unstable (a non-finite state, an overlap beyond the bound):
// what() names the step, the symptom and the likely cause.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(const std::string& what, long long step, double t)
      : std::runtime_error(what), step(step), t(t) {}
  long long step;
  double t;
};

}  // namespace granref
