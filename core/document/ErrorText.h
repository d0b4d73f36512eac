#pragma once

// The Qt side of ts::Error (model/Expected.h) for the document layer and
// above: messages are QStrings there, UTF-8 std::strings in the core.
//
//   if (!file)
//       return failure(QStringLiteral("%1: %2").arg(quoted(path), errorText(file)));

#include "model/Expected.h"

#include <QString>

namespace ts {

/// A Failed error with `message` (converted to UTF-8).
inline Error failure(const QString &message)
{
    return Error::failed(message.toStdString());
}

/// The message of `error` (empty for a cancel).
inline QString errorText(const Error &error)
{
    return QString::fromStdString(error.message);
}

/// The message of `result`'s error, or an empty string on success.
template <class T>
QString errorText(const Expected<T> &result)
{
    return QString::fromStdString(result.message());
}

} // namespace ts
