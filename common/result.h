// Result<T>: a value, or what is wrong with the input that should have given it.
//
// The one error convention below the programs: the compiler's model readers and every runtime
// module that can meet bad input (a blob, a file, a GL context that cannot be had) return a
// Result. The message says what is wrong and, where a file has lines, on which line; it never
// names the file, which the caller knows. The caller turns it into the one printed form with
// cli/'s error_message(path, error.line, error.what). A broken internal invariant is a bug and
// an assert, never an Error.
//
// Must not: format messages for printing, throw, or depend on anything but the standard library.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace orrery {

struct Error {
    std::string what; // one sentence, without the file's name
    int line = 0;     // 1-based line in the input the caller named, or 0 when lines do not apply
};

template <typename T> class [[nodiscard]] Result {
  public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & {
        assert(ok());
        return std::get<0>(state_);
    }
    const T& value() const& {
        assert(ok());
        return std::get<0>(state_);
    }
    T&& value() && {
        assert(ok());
        return std::get<0>(std::move(state_));
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const {
        assert(!ok());
        return std::get<1>(state_);
    }

  private:
    std::variant<T, Error> state_;
};

// Success carries nothing: the error alone, or none.
template <> class [[nodiscard]] Result<void> {
  public:
    Result() = default;
    Result(Error error) : error_(std::move(error)) {}

    bool ok() const { return !error_.has_value(); }
    explicit operator bool() const { return ok(); }
    const Error& error() const {
        assert(!ok());
        return *error_;
    }

  private:
    std::optional<Error> error_;
};

} // namespace orrery
