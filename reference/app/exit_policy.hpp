#pragma once
// The granref program's exit codes, for every command (README "Exit codes";
// ctest cli_exit_codes provokes each from each command):
//   0  done
//   1  a check failed (validate), or an I/O error or a failed helper (figures)
//   2  bad input, named: a case file, a flag, a data file, a checkpoint, a
//      table (InputError, std::invalid_argument; the command-line parser's
//      own errors too)
//   3  the run went unstable (InstabilityError): its outputs up to there are
//      kept, and its last good checkpoint
// guarded() applies it to one command: the command returns its code, or
// throws, and the exception's kind decides.
#include <iostream>
#include <stdexcept>

#include "granref/core/errors.hpp"

namespace granref::app {

enum ExitCode : int { kDone = 0, kFailed = 1, kBadInput = 2, kUnstable = 3 };

template <class Command>
int guarded(Command&& command) {
  try {
    return command();
  } catch (const InstabilityError& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kUnstable;
  } catch (const InputError& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kFailed;
  }
}

}  // namespace granref::app
