#pragma once
// The granref program's exit codes, for every command (README "Exit codes";
// ctest cli_exit_codes provokes each from each command):
//   0  done
//   1  a check failed (validate), or a helper failed (the figures)
//   2  bad input, named: a case file, a flag, a data file, a checkpoint, a
//      table (InputError, std::invalid_argument; the command-line parser's
//      own errors too)
//   3  the run went unstable (InstabilityError): its outputs up to there are
//      kept, and its last good checkpoint
//   4  a file or folder could not be written (IoError), named
//   5  stopped by a signal (Interrupted): resumable, the same command resumes
//   6  validate checked nothing (no case ran a check): not a pass
// guarded() applies it to one command: the command returns its code, or
// throws, and the exception's kind decides.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "granref/core/errors.hpp"

namespace granref::app {

enum ExitCode : int { kDone = 0, kFailed = 1, kBadInput = 2, kUnstable = 3, kIoError = 4, kInterrupted = 5,
                      kNothingChecked = 6 };

template <class Command>
int guarded(Command&& command) {
  try {
    return command();
  } catch (const InstabilityError& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kUnstable;
  } catch (const IoError& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kIoError;
  } catch (const std::filesystem::filesystem_error& e) {  // a folder that cannot be made, a file not renamed
    std::cerr << "granref: " << e.what() << "\n";
    return kIoError;
  } catch (const Interrupted& e) {
    std::cerr << "granref: " << e.what() << "\n";
    return kInterrupted;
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
