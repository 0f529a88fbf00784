// wsan/core/value_hash.hpp — hash_value for node-program values derived from their members, so that no field
// can be forgotten (a forgotten field silently merges distinct states in the explorer: proofs/explorer.md,
// "Fingerprints").
//
//   struct state {
//     level l = unreached;
//     node_id parent = no_node;
//     friend bool operator==(const state&, const state&) = default;
//     friend std::uint64_t hash_value(const state& s) { return wsan::hash_fields(s); }
//   };
//
// hash_fields(x) binds *every* member of the aggregate x with a structured binding whose size is the
// member count found by aggregate initialisation; a binding of the wrong size does not compile, so the
// hash always covers exactly the members `operator== = default` compares. Members are hashed by their own
// ADL hash_value when they have one, else as integers, enums, floating point (by bit pattern, +0 == -0
// excepted: both hash alike, as they compare equal), std::vector / std::array / std::optional / std::pair
// / std::tuple / std::string, or recursively as aggregates. Limits: aggregates with at most 16 members,
// no base classes, no C arrays as members (wrap them in std::array).
#pragma once

#include <array>        // std::array
#include <bit>          // std::bit_cast
#include <concepts>     // std::integral, std::floating_point
#include <cstddef>      // std::size_t
#include <cstdint>      // std::uint64_t
#include <optional>     // std::optional
#include <string>       // std::string
#include <tuple>        // std::tuple, std::apply
#include <type_traits>  // std::is_aggregate_v, std::is_enum_v
#include <utility>      // std::pair, std::declval
#include <vector>       // std::vector

#include "wsan/core/program.hpp"  // hash_mix

namespace wsan {

namespace detail {
struct any_member {
  template <class T>
  operator T() const;  // only in unevaluated contexts: converts to any member type
};
template <class T, class... A>
concept brace_constructible = requires { T{std::declval<A>()...}; };
/// The number of members of aggregate T: the largest k such that T{any, ..., any} (k times) compiles.
template <class T, class... A>
consteval std::size_t member_count() {
  if constexpr (sizeof...(A) > 16) return sizeof...(A);
  else if constexpr (brace_constructible<T, A..., any_member>) return member_count<T, A..., any_member>();
  else return sizeof...(A);
}

template <class T>
concept has_adl_hash = requires(const T& t) {
  { hash_value(t) } -> std::convertible_to<std::uint64_t>;
};
template <class T> struct is_std_vector : std::false_type {};
template <class T, class A> struct is_std_vector<std::vector<T, A>> : std::true_type {};
template <class T> struct is_std_array : std::false_type {};
template <class T, std::size_t N> struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T> struct is_std_optional : std::false_type {};
template <class T> struct is_std_optional<std::optional<T>> : std::true_type {};
template <class T> struct is_tuple_like : std::false_type {};
template <class A, class B> struct is_tuple_like<std::pair<A, B>> : std::true_type {};
template <class... A> struct is_tuple_like<std::tuple<A...>> : std::true_type {};

template <class T>
std::uint64_t hash_fields_of(const T& x);

template <class T>
std::uint64_t hash_one(const T& x) {
  if constexpr (std::is_same_v<T, bool>) return x ? 1 : 0;
  else if constexpr (std::integral<T>) return static_cast<std::uint64_t>(x);
  else if constexpr (std::is_enum_v<T>) return static_cast<std::uint64_t>(x);
  else if constexpr (std::floating_point<T>) return x == T(0) ? 0 : std::bit_cast<std::uint64_t>(static_cast<double>(x));
  else if constexpr (has_adl_hash<T>) return hash_value(x);
  else if constexpr (std::is_same_v<T, std::string>) {
    std::uint64_t h = hash_mix(0x5752, x.size());
    for (const char c : x) h = hash_mix(h, static_cast<unsigned char>(c));
    return h;
  } else if constexpr (is_std_vector<T>::value || is_std_array<T>::value) {
    std::uint64_t h = hash_mix(0x7ec, x.size());
    for (const auto& e : x) h = hash_mix(h, hash_one(e));
    return h;
  } else if constexpr (is_std_optional<T>::value) {
    return x ? hash_mix(1, hash_one(*x)) : 0;
  } else if constexpr (is_tuple_like<T>::value) {
    return std::apply([](const auto&... e) {
      std::uint64_t h = 0x7a9;
      ((h = hash_mix(h, hash_one(e))), ...);
      return h;
    }, x);
  } else {
    static_assert(std::is_aggregate_v<T>, "wsan::hash_fields: a member is neither hashable (no hash_value), a standard container, nor an aggregate");
    return hash_fields_of(x);
  }
}

template <class... M>
std::uint64_t combine_members(const M&... m) {
  std::uint64_t h = hash_mix(0xf1e1d5, sizeof...(M));
  ((h = hash_mix(h, hash_one(m))), ...);
  return h;
}

/// f(m1, ..., mk) for the k members of aggregate x, bound by one structured binding of exactly k names
/// (a wrong count does not compile). The one place that lists members; hashing and printing both use it.
template <class T, class F>
decltype(auto) apply_members(const T& x, F&& fn) {
  static_assert(std::is_aggregate_v<T>, "wsan::hash_fields / value_text need an aggregate (a struct with public members and no constructors)");
  constexpr std::size_t k = member_count<T>();
  static_assert(k <= 16, "wsan::hash_fields / value_text: at most 16 members (group them into sub-structs)");
  if constexpr (k == 0) { return fn(); }
  else if constexpr (k == 1) { const auto& [a] = x; return fn(a); }
  else if constexpr (k == 2) { const auto& [a, b] = x; return fn(a, b); }
  else if constexpr (k == 3) { const auto& [a, b, c] = x; return fn(a, b, c); }
  else if constexpr (k == 4) { const auto& [a, b, c, d] = x; return fn(a, b, c, d); }
  else if constexpr (k == 5) { const auto& [a, b, c, d, e] = x; return fn(a, b, c, d, e); }
  else if constexpr (k == 6) { const auto& [a, b, c, d, e, f] = x; return fn(a, b, c, d, e, f); }
  else if constexpr (k == 7) { const auto& [a, b, c, d, e, f, g] = x; return fn(a, b, c, d, e, f, g); }
  else if constexpr (k == 8) { const auto& [a, b, c, d, e, f, g, h] = x; return fn(a, b, c, d, e, f, g, h); }
  else if constexpr (k == 9) { const auto& [a, b, c, d, e, f, g, h, i] = x; return fn(a, b, c, d, e, f, g, h, i); }
  else if constexpr (k == 10) { const auto& [a, b, c, d, e, f, g, h, i, j] = x; return fn(a, b, c, d, e, f, g, h, i, j); }
  else if constexpr (k == 11) { const auto& [a, b, c, d, e, f, g, h, i, j, l] = x; return fn(a, b, c, d, e, f, g, h, i, j, l); }
  else if constexpr (k == 12) { const auto& [a, b, c, d, e, f, g, h, i, j, l, m] = x; return fn(a, b, c, d, e, f, g, h, i, j, l, m); }
  else if constexpr (k == 13) { const auto& [a, b, c, d, e, f, g, h, i, j, l, m, o] = x; return fn(a, b, c, d, e, f, g, h, i, j, l, m, o); }
  else if constexpr (k == 14) { const auto& [a, b, c, d, e, f, g, h, i, j, l, m, o, p] = x; return fn(a, b, c, d, e, f, g, h, i, j, l, m, o, p); }
  else if constexpr (k == 15) { const auto& [a, b, c, d, e, f, g, h, i, j, l, m, o, p, q] = x; return fn(a, b, c, d, e, f, g, h, i, j, l, m, o, p, q); }
  else { const auto& [a, b, c, d, e, f, g, h, i, j, l, m, o, p, q, r] = x; return fn(a, b, c, d, e, f, g, h, i, j, l, m, o, p, q, r); }
}

template <class T>
std::uint64_t hash_fields_of(const T& x) {
  return apply_members(x, [](const auto&... m) { return combine_members(m...); });
}
}  // namespace detail

/// A hash of every member of aggregate x (see the header comment). Use it as the body of hash_value.
template <class T>
std::uint64_t hash_fields(const T& x) {
  return detail::hash_fields_of(x);
}

namespace detail {
template <class T>
concept has_adl_describe = requires(const T& t) {
  { describe(t) } -> std::convertible_to<std::string>;
};
template <class T>
std::string text_one(const T& x);
template <class... M>
std::string text_members(const M&... m) {
  std::string out = "{";
  bool first = true;
  ((out += (first ? "" : ", ") + text_one(m), first = false), ...);
  return out + "}";
}
template <class T>
std::string text_fields_of(const T& x) {
  return apply_members(x, [](const auto&... m) { return text_members(m...); });
}
template <class T>
std::string text_one(const T& x) {
  if constexpr (has_adl_describe<T>) return describe(x);
  else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
  else if constexpr (std::is_same_v<T, std::uint32_t>) return x == std::uint32_t(-1) ? "-" : std::to_string(x);  // no_node, unreached
  else if constexpr (std::integral<T>) return std::to_string(+x);
  else if constexpr (std::is_enum_v<T>) return std::to_string(static_cast<long long>(x));
  else if constexpr (std::floating_point<T>) return std::to_string(x);
  else if constexpr (std::is_same_v<T, std::string>) return x;
  else if constexpr (is_std_vector<T>::value || is_std_array<T>::value) {
    std::string out = "[";
    for (std::size_t i = 0; i < x.size(); ++i) out += (i ? ", " : "") + text_one(x[i]);
    return out + "]";
  } else if constexpr (is_std_optional<T>::value) {
    return x ? text_one(*x) : std::string("none");
  } else if constexpr (is_tuple_like<T>::value) {
    return std::apply([](const auto&... e) { return text_members(e...); }, x);
  } else if constexpr (std::is_aggregate_v<T>) {
    return text_fields_of(x);
  } else {
    return "?";
  }
}
}  // namespace detail

/// A one-line text of a value for counterexample traces: the value's own ADL `describe(x)` when it has
/// one, else its members in braces, e.g. "{0, 2, true, false}" (32-bit all-ones, no_node and unreached,
/// print as "-"). The default formatter of the explorer's traces.
template <class T>
std::string value_text(const T& x) {
  return detail::text_one(x);
}

}  // namespace wsan
