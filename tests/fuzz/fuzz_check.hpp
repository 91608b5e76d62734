#pragma once
/// \file fuzz_check.hpp
/// The oracles every harness shares: what DESIGN.md promises about a user error (one line, naming
/// the file) checked on each diagnostic a reader reports. A broken promise aborts the harness, so
/// libFuzzer records the input as a crash like any sanitizer report.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "atlas/diagnostics.hpp"

namespace np::fuzz {

/// Aborts with `what` and `line` on stderr (the input is saved by libFuzzer).
[[noreturn]] inline void broken(const char* what, const std::string& line) {
  std::fprintf(stderr, "fuzz oracle: %s: %s\n", what, line.c_str());
  std::abort();
}

/// A user-facing line: non-empty, one line, at most a few kB whatever the input holds.
inline void check_line(const std::string& line) {
  if (line.empty()) broken("empty error line", line);
  if (line.find('\n') != std::string::npos || line.find('\r') != std::string::npos) {
    broken("error message spans several lines", line);
  }
  if (line.size() > 4096) broken("error line longer than 4096 bytes", line.substr(0, 200));
}

/// Every diagnostic names `file` and formats to one proper line.
inline void check_diagnostics(const Diagnostics& diag, std::string_view file) {
  for (const Diagnostic& d : diag.items()) {
    if (d.file != file) broken("diagnostic names another file", format(d));
    check_line(format(d));
  }
}

/// A reader that failed must say why.
inline void check_failed(const Diagnostics& diag, std::string_view file) {
  if (diag.empty()) broken("reader failed without a diagnostic", std::string(file));
  check_diagnostics(diag, file);
}

}  // namespace np::fuzz
