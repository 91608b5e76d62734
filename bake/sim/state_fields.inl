// The State field list (model.hpp): the one list checkpoints, hashes and equality iterate.
#pragma once


namespace np::sim {
namespace detail {
template <class S, class F>
void visit_state(S& s, F& f) {
  using D = std::conditional_t<std::is_const_v<S>, const double, double>;
  using U = std::conditional_t<std::is_const_v<S>, const std::uint64_t, std::uint64_t>;
  f("x", std::span<D>(s.x.data(), static_cast<std::size_t>(s.x.size())));
  f("v", std::span<D>(s.v.data(), static_cast<std::size_t>(s.v.size())));
  f("tool", std::span<D>(s.tool.data(), static_cast<std::size_t>(s.tool.size())));
  f("tool_aux", std::span<D>(s.tool_aux.data(), static_cast<std::size_t>(s.tool_aux.size())));
  f("rng", std::span<U>(s.rng.data(), s.rng.size()));
  static_assert(sizeof(std::int64_t) == sizeof(std::uint64_t));
  f("step", std::span<U>(reinterpret_cast<U*>(&s.step), 1));
  f("calm", std::span<U>(s.calm.data(), s.calm.size()));
}
}  // namespace detail

// A new State member must be added to visit_state above, then this size updated.
static_assert(sizeof(State) == 4 * sizeof(Eigen::Matrix3Xd) + 4 * sizeof(std::uint64_t) + sizeof(std::int64_t) +
                                   sizeof(std::vector<std::uint64_t>),
              "State changed: add the new field to detail::visit_state");

template <class F>
void for_each_field(State& state, F&& f) {
  detail::visit_state(state, f);
}
template <class F>
void for_each_field(const State& state, F&& f) {
  detail::visit_state(state, f);
}

}  // namespace np::sim
