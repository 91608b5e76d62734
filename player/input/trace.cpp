#include "player/input/trace.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "atlas/bounded_file.hpp"
#include "atlas/diagnostics.hpp"
#include "atlas/staged_path.hpp"

namespace np::input {
namespace {

std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// Splits a line into whitespace-separated tokens with their 1-based columns, dropping comments.
struct Token {
  std::string_view text;
  int column;
};
std::vector<Token> tokens_of(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '#') break;
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '#') ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::string& file, int line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const Token& at, const std::string& message, const std::string& fix) const {
    throw UserError(ExitCode::kBadInput, Diagnostic{file_, line_, at.column, "", message, fix});
  }
  double number(const Token& t, const char* what) const {
    double v = 0.0;
    const auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size() || !std::isfinite(v)) {
      fail(t, std::string("expected a number for ") + what + ", got '" + echo(t.text) + "'",
           "write a plain decimal number");
    }
    return v;
  }

 private:
  const std::string& file_;
  int line_;
};

}  // namespace

Trace parse_trace(const std::string& text, const std::string& file) {
  Trace trace;
  trace.file = file;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool seen_header = false;
  double last_t = -INFINITY;
  int last_event_line = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const auto tok = tokens_of(raw);
    if (tok.empty()) continue;
    const LineParser p(file, line_no);
    if (!seen_header) {
      if (tok[0].text != kTraceFormat || tok.size() != 2 || tok[1].text != "1") {
        p.fail(tok[0], "not a noodlepan trace (the first line must be 'noodlepan-trace 1')",
               "record one with 'player --record FILE' or see docs/player.md for the format");
      }
      seen_header = true;
      continue;
    }
    if (tok[0].text == "dt_s") {
      if (tok.size() != 2) p.fail(tok[0], "'dt_s' takes one number", "write e.g. 'dt_s 0.0166667'");
      trace.dt_s = p.number(tok[1], "dt_s");
      if (!(trace.dt_s >= kMinTraceDtS && trace.dt_s <= 1.0)) {
        p.fail(tok[1], "dt_s must be in [0.0001, 1] s", "use 1/fps, e.g. 0.0166667");
      }
      continue;
    }
    InputEvent e;
    e.t_s = p.number(tok[0], "the timestamp");
    if (e.t_s < 0.0) p.fail(tok[0], "timestamp is negative", "timestamps count seconds from the trace's start");
    if (e.t_s < last_t) p.fail(tok[0], "timestamp goes backwards", "sort the lines by time");
    last_t = e.t_s;
    last_event_line = line_no;
    if (tok.size() < 2) p.fail(tok[0], "missing event kind after the timestamp", "see docs/player.md for the kinds");
    const auto kind = event_kind_from_string(tok[1].text);
    if (!kind) {
      p.fail(tok[1], "unknown event kind '" + echo(tok[1].text) + "'",
             "use wii_accel, wii_gyro, pad_accel, pad_gyro, button, pointer, stick, connected or disconnected");
    }
    e.kind = *kind;
    const auto want = [&](std::size_t n, const char* usage) {
      if (tok.size() != n + 2) p.fail(tok[1], "'" + echo(tok[1].text) + "' takes " + usage, "fix the line's values");
    };
    switch (e.kind) {
      case EventKind::kButton: {
        want(2, "a button and down|up");
        const auto b = button_from_string(tok[2].text);
        if (!b) p.fail(tok[2], "unknown button '" + echo(tok[2].text) + "'",
                       "use tilt_left, tilt_right, tilt_away, tilt_near, shake, spatula, reset or quit");
        if (tok[3].text != "down" && tok[3].text != "up") p.fail(tok[3], "expected 'down' or 'up'", "write down or up");
        e.code = static_cast<int>(*b);
        e.down = tok[3].text == "down";
        break;
      }
      case EventKind::kConnected:
      case EventKind::kDisconnected: {
        want(1, "a source");
        const auto s = source_from_string(tok[2].text);
        if (!s) p.fail(tok[2], "unknown source '" + echo(tok[2].text) + "'", "use wiimote, controller or keyboard");
        e.code = static_cast<int>(*s);
        break;
      }
      default:
        want(3, "three numbers");
        for (int i = 0; i < 3; ++i) e.v[static_cast<std::size_t>(i)] = p.number(tok[static_cast<std::size_t>(i) + 2], "a value");
        break;
    }
    trace.events.push_back(e);
  }
  if (!seen_header) {
    throw UserError(ExitCode::kBadInput, Diagnostic{file, 1, 1, "", "empty trace (no 'noodlepan-trace 1' header)",
                                                    "record one with 'player --record FILE'"});
  }
  // Compared as doubles, before any cast: t = 1e300 or dt_s = 1e-300 must not overflow a long.
  if (trace.duration_s() / trace.dt_s > static_cast<double>(kMaxReplayFrames)) {
    throw UserError(ExitCode::kBadInput,
                    Diagnostic{file, last_event_line, 1, "", "the last event at " + echo(number(trace.duration_s())) +
                                                                 " s is beyond the " + std::to_string(kMaxReplayFrames) + " frames a replay may run",
                               "cut the trace, or record it again with 'player --record FILE'"});
  }
  return trace;
}

long Trace::replay_frames() const { return static_cast<long>(std::ceil(duration_s() / dt_s)) + 1; }

Trace read_trace(const std::filesystem::path& path) {
  Diagnostics diag;
  const std::optional<std::string> text =
      read_bounded(path, kMaxTraceBytes, "the trace file", "check the path after replay: (data/traces/ has examples)", diag);
  if (!text) throw first_problem(diag, ExitCode::kBadInput);
  return parse_trace(*text, path.string());
}

std::string format_event(const InputEvent& e) {
  std::string s = number(e.t_s) + ' ' + std::string(to_string(e.kind));
  switch (e.kind) {
    case EventKind::kButton:
      return s + ' ' + std::string(to_string(static_cast<Button>(e.code))) + (e.down ? " down" : " up");
    case EventKind::kConnected:
    case EventKind::kDisconnected:
      return s + ' ' + std::string(to_string(static_cast<Source>(e.code)));
    default:
      return s + ' ' + number(e.v[0]) + ' ' + number(e.v[1]) + ' ' + number(e.v[2]);
  }
}

std::string format_trace(const Trace& t) {
  std::string s = std::string(kTraceFormat) + " 1\ndt_s " + number(t.dt_s) + "\n";
  for (const InputEvent& e : t.events) s += format_event(e) + '\n';
  return s;
}

TraceWriter::TraceWriter(std::filesystem::path path, double dt_s)
    : path_(std::move(path)), temp_(StagedPath::staging_path_for(path_)) {
  require_writable_parent(path_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) fail_io(path_.string(), "cannot create the trace file", "choose a writable directory for --record");
  out_ << kTraceFormat << " 1\ndt_s " << number(dt_s) << '\n';
}

TraceWriter::~TraceWriter() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void TraceWriter::write(const InputEvent& e) { out_ << format_event(e) << '\n'; }

void TraceWriter::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  std::error_code ec;
  if (ok) std::filesystem::rename(temp_, path_, ec);
  if (!ok || ec) {
    std::filesystem::remove(temp_, ec);
    fail_io(path_.string(), "could not write the trace (disk full?)", "free space or record elsewhere");
  }
  committed_ = true;
}

}  // namespace np::input
