#include "atlas/diagnostics.hpp"

#include <ostream>

namespace np {
namespace {

// Key paths are built from the input's own keys; a line must stay readable whatever they hold.
constexpr std::size_t kMaxKeyChars = 120;

std::string capped(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars - 3) + "...";
}

}  // namespace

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
  if (!d.key.empty()) out += capped(d.key, kMaxKeyChars) + ": ";
  out += d.message;
  if (!d.fix.empty()) out += " (fix: " + d.fix + ")";
  // One line of text, always: a message built from user text (or a library's message quoting a
  // byte of a binary file) must not break the format or the terminal.
  for (char& c : out) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    else if ((c >= 0 && c < 0x20) || c == 0x7f) c = '?';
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
