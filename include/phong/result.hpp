// Result<T>: a value, or an Error whose message names the file and place of bad input
// ("bunny.obj:42:7: face index 913 out of range"). Bad input is a value, not a crash.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace phong {

struct Error {
  std::string message;
};

template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

}  // namespace phong
