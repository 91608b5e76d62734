#include "atlas/diagnostics.hpp"

#include <ostream>

namespace np {

std::string format(const Diagnostic& d) {
  std::string out;
  if (!d.file.empty()) {
    out += d.file;
    if (d.line > 0) {
      out += ':' + std::to_string(d.line);
      if (d.column > 0) out += ':' + std::to_string(d.column);
    }
    out += ": ";
  }
  out += "error: ";
  if (!d.key.empty()) out += d.key + ": ";
  out += d.message;
  if (!d.fix.empty()) out += " (fix: " + d.fix + ")";
  // One line, always: a message built from user text must not break the format.
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

void Diagnostics::print(std::ostream& os) const {
  for (const Diagnostic& d : items_) os << format(d) << '\n';
}

void fail_input(const std::string& file, const std::string& key, const std::string& message,
                const std::string& fix) {
  throw UserError(ExitCode::kBadInput, Diagnostic{file, 0, 0, key, message, fix});
}

void fail_io(const std::string& file, const std::string& message, const std::string& fix) {
  throw UserError(ExitCode::kIo, Diagnostic{file, 0, 0, "", message, fix});
}

UserError first_problem(const Diagnostics& diag, ExitCode code) {
  Diagnostic first = diag.items().front();
  if (diag.size() > 1) first.message += " (and " + std::to_string(diag.size() - 1) + " more problems)";
  return UserError(code, first);
}

}  // namespace np
