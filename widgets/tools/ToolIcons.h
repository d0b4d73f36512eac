#pragma once

#include <QIcon>
#include <QString>

namespace ts {

/// The icon of a tool ("silhouette", "split", "stroke", "select"), drawn in
/// code so that it follows the palette's colours and scales to any size.
QIcon toolIcon(const QString &toolId);

} // namespace ts
