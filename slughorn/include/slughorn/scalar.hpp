#pragma once

// slug_t, cv() and the _cv literal: every slughorn value is single precision, because the
// shaders are; these make each conversion to it explicit instead of a silent double narrowing.

namespace slughorn {

using slug_t = float;

// Explicit conversion of a computed value (int, double, ...) to slug_t.
template<typename T>
constexpr slug_t cv(T value) noexcept { return static_cast<slug_t>(value); }

namespace literals {

// 0.5_cv is a slug_t literal, never a double narrowed later.
constexpr slug_t operator""_cv(long double value) noexcept { return static_cast<slug_t>(value); }

// 1_cv: integral spelling of the same.
constexpr slug_t operator""_cv(unsigned long long value) noexcept { return static_cast<slug_t>(value); }

} // namespace literals

} // namespace slughorn
