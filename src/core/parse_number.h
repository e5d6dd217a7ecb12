#pragma once
// A number that must make up the whole of a text, as prisme reads back what it wrote into
// EXR metadata: nullopt for an empty text, trailing characters, or a value out of the type's
// range. std::from_chars, never std::stoi and its kin: those throw std::invalid_argument
// and std::out_of_range, which reached users as a bare "stoull".
#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace prisme {

template <class T>
std::optional<T> parseWhole(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace prisme
