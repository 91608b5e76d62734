// Fuzzes the replay trace reader (player --input replay:TRACE): parse_trace either throws a
// UserError (exit 2) or returns a trace whose frame count is bounded and which reads back
// unchanged from its own text (format_trace is what --record writes).
#include <cstddef>
#include <cstdint>
#include <string>

#include "player/input/trace.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr const char* kFile = "fuzz/input.trace";

void check_accepted(const np::input::Trace& t) {
  const long frames = t.replay_frames();
  if (frames < 1 || frames > np::input::kMaxReplayFrames + 1) {
    np::fuzz::broken("accepted trace replays an unbounded frame count", std::to_string(frames));
  }
  const np::input::Trace again = np::input::parse_trace(np::input::format_trace(t), kFile);
  if (np::input::format_trace(again) != np::input::format_trace(t) || again.events.size() != t.events.size()) {
    np::fuzz::broken("trace does not read back as written", np::input::format_trace(t).substr(0, 200));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_accepted(np::input::parse_trace(text, kFile));
  } catch (const np::UserError& e) {
    if (e.code() != np::ExitCode::kBadInput) np::fuzz::broken("trace error is not exit 2", e.what());
    np::fuzz::check_line(e.what());
  }
  return 0;
}
