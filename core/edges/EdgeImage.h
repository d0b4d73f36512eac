#pragma once

// A photo's edges, prepared once per photo for outlines that follow them: the
// magnetic Silhouette and Split tools (edges/LiveWire.h) and the Snap to Edges
// commands (edges/EdgeSnap.h). Algorithms: docs/algorithms/edges.md.
//
// Two parts:
//  * the photo smoothed a little (Gaussian, sigma 1 px) as 8-bit RGB at full
//    resolution: a line snaps to where its colour changes most across it,
//    measured on profiles at sub-pixel positions (3 bytes a pixel);
//  * a working level of at most `maxWorkingPixels` (an area-averaged
//    reduction of the smoothed photo) with, per pixel, the strength of its
//    colour gradient and the edge's direction, for the live wire's shortest
//    paths (3 bytes a working pixel).
//
// Points are image points of the spec: the centre of pixel (i, j) is
// (i + 0.5, j + 0.5). Colours are in [0, 1] per channel; a grey or two-channel
// photo counts as grey RGB, alpha is ignored.

#include "image/ImageBuffer.h"
#include "model/Vec2.h"

#include <cstdint>
#include <memory>

namespace ts {

class EdgeImage
{
public:
    explicit EdgeImage(const ImageBuffer &image, long maxWorkingPixels = 2'000'000);
    ~EdgeImage();
    EdgeImage(const EdgeImage &) = delete;
    EdgeImage &operator=(const EdgeImage &) = delete;

    int width() const { return m_width; }
    int height() const { return m_height; }
    bool isEmpty() const { return m_width <= 0 || m_height <= 0; }

    /// How much the colour changes across p in the unit direction n: the RGB
    /// distance between the points half a pixel before and after p
    /// (0 .. sqrt(3)). Points outside the photo take the nearest edge pixel.
    double strengthAcross(Vec2 p, Vec2 n) const;

    // ---- The working level: working pixel (i, j) covers image points
    // [i * scaleX, (i + 1) * scaleX) x [j * scaleY, (j + 1) * scaleY).
    int workingWidth() const { return m_workWidth; }
    int workingHeight() const { return m_workHeight; }
    double scaleX() const { return m_scaleX; }
    double scaleY() const { return m_scaleY; }
    /// Gradient strength of each working pixel, 0..255, saturating at the
    /// photo's strong edges (its 98th percentile of gradient magnitude).
    const std::uint8_t *strength() const { return m_strength.get(); }
    /// Unit direction along the edge (perpendicular to the gradient), x and y
    /// scaled by 127, per working pixel.
    const std::int8_t *tangent() const { return m_tangent.get(); }
    /// The centre of working pixel (i, j) as an image point.
    Vec2 workingCentre(int i, int j) const { return {(i + 0.5) * m_scaleX, (j + 0.5) * m_scaleY}; }

    /// The point of the strongest edge within `radius` image pixels of p, or
    /// p itself when there is no edge there (strength below a quarter of
    /// the saturation). Found on the working level, then placed to sub-pixel
    /// accuracy across the edge at full resolution.
    Vec2 snapPoint(Vec2 p, double radius) const;

private:
    int m_width = 0;
    int m_height = 0;
    std::unique_ptr<std::uint8_t[]> m_rgb; // smoothed photo, 3 bytes a pixel
    int m_workWidth = 0;
    int m_workHeight = 0;
    double m_scaleX = 1.0;
    double m_scaleY = 1.0;
    std::unique_ptr<std::uint8_t[]> m_strength;
    std::unique_ptr<std::int8_t[]> m_tangent;

    void colourAt(Vec2 p, float rgb[3]) const;
};

} // namespace ts
