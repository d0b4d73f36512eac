#pragma once

// What the files of ShapePalettes and its gesture tools share
// (ShapePalettes.cpp: layout, coordinates, placements and the tools' life
// cycle; ShapePalettes_Gestures.cpp: the mouse and keys, forwarded to the
// active tool; ShapePalettes_Paint.cpp: drawing; PartnerPathTool.cpp and
// PlacementTool.cpp: the gestures). Not for use elsewhere.

#include "model/Project.h"

#include <QCoreApplication>
#include <QString>

namespace ts::shapepalettes {

inline QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

/// A message of the palettes' gestures, in the palettes' translation context
/// (the gesture tools keep the texts the palettes had).
inline QString paletteText(const char *text)
{
    return QCoreApplication::translate("ts::ShapePalettes", text);
}

/// The index of a palette in the widget's arrays (convex first).
inline int slot(PaletteKind kind)
{
    return kind == PaletteKind::Convex ? 0 : 1;
}

constexpr double kHandleRadius = 6.0; // widget pixels

} // namespace ts::shapepalettes
