#include "player/input/input_event.hpp"

namespace np::input {
namespace {

constexpr std::array<std::string_view, 9> kKindNames{"wii_accel", "wii_gyro",  "pad_accel",
                                                     "pad_gyro",  "button",    "pointer",
                                                     "connected", "disconnected", "stick"};
constexpr std::array<std::string_view, static_cast<int>(Button::kCount)> kButtonNames{
    "tilt_left", "tilt_right", "tilt_away", "tilt_near", "shake", "spatula", "reset", "quit"};
constexpr std::array<std::string_view, 4> kSourceNames{"wiimote", "controller", "keyboard", "replay"};

template <typename E, std::size_t N>
std::optional<E> find_name(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == s) return static_cast<E>(i);
  }
  return std::nullopt;
}

}  // namespace

std::string_view to_string(EventKind k) { return kKindNames.at(static_cast<std::size_t>(k)); }
std::string_view to_string(Button b) { return kButtonNames.at(static_cast<std::size_t>(b)); }
std::string_view to_string(Source s) { return kSourceNames.at(static_cast<std::size_t>(s)); }
std::optional<EventKind> event_kind_from_string(std::string_view s) { return find_name<EventKind>(kKindNames, s); }
std::optional<Button> button_from_string(std::string_view s) { return find_name<Button>(kButtonNames, s); }
std::optional<Source> source_from_string(std::string_view s) { return find_name<Source>(kSourceNames, s); }

InputEvent button_event(double t_s, Button b, bool down) {
  InputEvent e;
  e.t_s = t_s;
  e.kind = EventKind::kButton;
  e.code = static_cast<int>(b);
  e.down = down;
  return e;
}

InputEvent vector_event(double t_s, EventKind kind, double x, double y, double z) {
  InputEvent e;
  e.t_s = t_s;
  e.kind = kind;
  e.v = {x, y, z};
  return e;
}

InputEvent source_event(double t_s, EventKind kind, Source source) {
  InputEvent e;
  e.t_s = t_s;
  e.kind = kind;
  e.code = static_cast<int>(source);
  return e;
}

}  // namespace np::input
