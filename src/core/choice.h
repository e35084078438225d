#pragma once
// A configuration choice (physics.engine = "ode" | "mujoco", ...) is an enum class with one table of its values
// and their names, `choices(E)`, declared beside the enum (core/config_choices.h) and found by argument-dependent
// lookup. The name is the one configs/default.toml, --set and every file Snakebot writes spell the value with;
// it is written there only. The config loader parses each name once (core/config.cpp); everything after it
// compares values, never text.
#include <fmt/format.h>

#include <array>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

namespace snakebot {

template <class E>
struct ChoiceName {
  E value;
  std::string_view name;
};

// An enum with a table of names.
template <class E>
concept Choice = std::is_enum_v<E> && requires(E e) {
  { choices(e).front() } -> std::convertible_to<ChoiceName<E>>;
};

// The name of `value` in `table`: its table of names (choices), or another's spelling of them (MJCF's).
template <class E, std::size_t N>
constexpr std::string_view name_in(const std::array<ChoiceName<E>, N>& table, E value) {
  for (const ChoiceName<E>& c : table)
    if (c.value == value) return c.name;
  throw std::logic_error("name_in: a choice without a name in the table");
}

template <Choice E>
constexpr std::string_view to_string(E value) {
  return name_in(choices(value), value);
}

// The value named `name`, or nullopt when the table has no such name.
template <Choice E>
constexpr std::optional<E> parse_choice(std::string_view name) {
  for (const ChoiceName<E>& c : choices(E{}))
    if (c.name == name) return c.value;
  return std::nullopt;
}

// A choice on a stream is its name (test messages, gtest's printing of values).
template <Choice E>
std::ostream& operator<<(std::ostream& os, E value) {
  return os << to_string(value);
}

// Every name, in the table's order: what an error lists as the allowed values.
template <Choice E>
std::vector<std::string_view> choice_names() {
  std::vector<std::string_view> names;
  for (const ChoiceName<E>& c : choices(E{})) names.push_back(c.name);
  return names;
}

}  // namespace snakebot

// fmt::format("{}", choice) writes its name, as a config file spells it.
template <snakebot::Choice E>
struct fmt::formatter<E> : fmt::formatter<std::string_view> {
  auto format(E value, fmt::format_context& ctx) const {
    return fmt::formatter<std::string_view>::format(snakebot::to_string(value), ctx);
  }
};
