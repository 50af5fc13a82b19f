// std::bit_cast for C++ libraries that lack it (emscripten 3.1.6's libc++, LLVM 14, declares
// no std::bit_cast in <bit>): the texture sampler reads a float's bits with it. The compiler's
// __builtin_bit_cast is what libc++ itself implements it with; the same contract (sizes equal,
// both types trivially copyable). A no-op where the library has its own.
#pragma once

#include <version>

#if defined(__cplusplus) && !defined(__cpp_lib_bit_cast)
#include <bit>
#include <type_traits>

namespace std {

template <class To, class From>
requires(sizeof(To) == sizeof(From) && is_trivially_copyable_v<To> &&
         is_trivially_copyable_v<From>) constexpr To bit_cast(const From& from) noexcept {
  return __builtin_bit_cast(To, from);
}

}  // namespace std
#endif
