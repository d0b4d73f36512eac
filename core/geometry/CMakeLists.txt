# Region geometry: masks, splits, subregions, coverage, strokes, palettes,
# polyline cleanup. Standard library only.
target_sources(texsketch_core PRIVATE
    ArcLength.h ArcLength.cpp
    FreehandCleanup.h FreehandCleanup.cpp
    Limits.h
    Orientation.h Orientation.cpp
    PaletteNormal.h PaletteNormal.cpp
    PlacementTransform.h PlacementTransform.cpp
    PolylineSimplify.h PolylineSimplify.cpp
    PolylineSmooth.h PolylineSmooth.cpp
    RegionGrid.h RegionGrid.cpp
    RegionStats.h RegionStats.cpp
    RotationDrag.h RotationDrag.cpp
    SilhouetteCoverage.h SilhouetteCoverage.cpp
    SilhouetteMask.h SilhouetteMask.cpp
    SplitCuts.h SplitCuts.cpp
    StrokePixels.h StrokePixels.cpp
    Subregions.h Subregions.cpp
    detail/MonotoneSearch.h)
