#pragma once

// The one error type of TexSketch (io, export, the command line): a value or
// an Error that says, in the user's words, which file and what is wrong.
// Nothing that reads or writes files throws; it returns an Expected.
//
//   Expected<ImageBuffer> image = readImageFile(path);
//   if (!image)
//       return image.error();            // passes the message up unchanged
//   use(*image);
//
// Expected<void> is the result of an operation without a value (a save, an
// export). C++23's std::expected has the same shape; this is the subset the
// project needs, for C++20.

#include <string>
#include <utility>
#include <variant>

namespace ts {

struct Error {
    enum class Kind {
        Failed, ///< the operation failed; `message` says why
        Cancelled, ///< the user cancelled it; nothing to report
    };

    /// UTF-8, one or two sentences for the user, naming the file (when there
    /// is one) and the problem. Empty only for Kind::Cancelled.
    std::string message;
    Kind kind = Kind::Failed;

    static Error failed(std::string message) { return {std::move(message), Kind::Failed}; }
    static Error cancelled() { return {{}, Kind::Cancelled}; }
    bool isCancelled() const { return kind == Kind::Cancelled; }
};

template <class T>
class [[nodiscard]] Expected
{
public:
    Expected(T value)
        : m_state(std::in_place_index<0>, std::move(value))
    { }
    Expected(Error error)
        : m_state(std::in_place_index<1>, std::move(error))
    { }

    bool ok() const { return m_state.index() == 0; }
    explicit operator bool() const { return ok(); }
    bool cancelled() const { return !ok() && error().isCancelled(); }

    /// The value; only when ok() (else std::bad_variant_access).
    T &value() & { return std::get<0>(m_state); }
    const T &value() const & { return std::get<0>(m_state); }
    T &&value() && { return std::get<0>(std::move(m_state)); }
    T &operator*() & { return value(); }
    const T &operator*() const & { return value(); }
    T &&operator*() && { return std::move(*this).value(); }
    T *operator->() { return &value(); }
    const T *operator->() const { return &value(); }

    /// The error; only when !ok() (else std::bad_variant_access).
    const Error &error() const { return std::get<1>(m_state); }
    /// The error's message, or an empty string on success.
    const std::string &message() const
    {
        static const std::string none;
        return ok() ? none : error().message;
    }

private:
    std::variant<T, Error> m_state;
};

template <>
class [[nodiscard]] Expected<void>
{
public:
    Expected() = default;
    Expected(Error error)
        : m_error(std::move(error))
        , m_ok(false)
    { }

    bool ok() const { return m_ok; }
    explicit operator bool() const { return m_ok; }
    bool cancelled() const { return !m_ok && m_error.isCancelled(); }

    /// The error; an empty Failed one when ok().
    const Error &error() const { return m_error; }
    /// The error's message, or an empty string on success.
    const std::string &message() const { return m_error.message; }

private:
    Error m_error;
    bool m_ok = true;
};

} // namespace ts
