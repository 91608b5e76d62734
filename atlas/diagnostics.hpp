#pragma once
/// \file diagnostics.hpp
/// User-facing errors as values: every error a user can cause becomes one `Diagnostic`, printed as
/// one line that names the file, the place (line:column or a dataset/key path) and the fix.

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "atlas/exit_codes.hpp"

namespace np {

/// One user-facing problem. `line`/`column` are 1-based; 0 means "not known" and is omitted.
struct Diagnostic {
  std::string file;     ///< the file the problem is in ("" for command-line arguments)
  int line = 0;         ///< 1-based line, 0 if not applicable
  int column = 0;       ///< 1-based column, 0 if not applicable
  std::string key;      ///< dotted key path ("noodles.mass_kg") or dataset path ("/frames/positions")
  std::string message;  ///< what is wrong
  std::string fix;      ///< how to fix it ("" if nothing useful can be said)
};

/// Formats `d` as the one line users see:
/// `file:line:column: error: key: message (fix: ...)`.
std::string format(const Diagnostic& d);

/// A list of diagnostics collected while loading or validating; loaders report every problem
/// they find rather than stopping at the first.
class Diagnostics {
 public:
  /// Appends one problem.
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  /// Gives `fix` to the problems from index `first` on that name none: a reader's checks say what
  /// is wrong, and its caller knows the one remedy they share (e.g. rebake the file).
  void default_fix(std::size_t first, const std::string& fix) {
    for (std::size_t i = first; i < items_.size(); ++i) {
      if (items_[i].fix.empty()) items_[i].fix = fix;
    }
  }
  /// True when nothing was reported.
  bool empty() const { return items_.empty(); }
  /// Number of problems reported.
  std::size_t size() const { return items_.size(); }
  /// The reported problems, in report order.
  const std::vector<Diagnostic>& items() const { return items_; }
  /// Prints each problem as one line (see `format`).
  void print(std::ostream& os) const;

 private:
  std::vector<Diagnostic> items_;
};

/// Thrown by CLI-level code (never by model code) to end a command with a diagnostic and an exit
/// code. `main` catches it, prints `what()` as one line and returns `code`.
class UserError : public std::runtime_error {
 public:
  UserError(ExitCode code, const Diagnostic& d) : std::runtime_error(format(d)), code_(code) {}
  UserError(ExitCode code, const std::string& line) : std::runtime_error(line), code_(code) {}
  /// The exit code the process should end with.
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

/// The first of `diag`'s problems as a UserError with `code`, its message saying how many more
/// there were (readers report everything; a command ends on one line). `diag` must not be empty.
UserError first_problem(const Diagnostics& diag, ExitCode code);

/// Shorthand for a bad-input error (exit 2) about `file`.
[[noreturn]] void fail_input(const std::string& file, const std::string& key, const std::string& message,
                             const std::string& fix);
/// Shorthand for an I/O error (exit 3) about `file`.
[[noreturn]] void fail_io(const std::string& file, const std::string& message, const std::string& fix);

}  // namespace np
