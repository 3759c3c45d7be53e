// One table of names per enum: how files, the command line and the output spell each value.
// Every parser and formatter of an enum goes through its table, so a name is written once.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace omnicaster {

template <typename Enum, std::size_t N>
struct NameTable {
  std::array<std::pair<Enum, std::string_view>, N> entries;

  // The name of `value` (every value of the enum has one).
  constexpr std::string_view name(Enum value) const {
    for (const auto& [v, n] : entries) {
      if (v == value) return n;
    }
    return "?";
  }
  // The value named `text`, if any.
  constexpr std::optional<Enum> find(std::string_view text) const {
    for (const auto& [v, n] : entries) {
      if (n == text) return v;
    }
    return std::nullopt;
  }
  // The names in table order (for messages and suggestions).
  constexpr std::array<std::string_view, N> names() const {
    std::array<std::string_view, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = entries[i].second;
    return out;
  }
};

}  // namespace omnicaster
