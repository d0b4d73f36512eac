# Exports: flattened (PNG, JPEG, TIFF, EXR), layered (OpenRaster, multi-part
# EXR, multi-page TIFF) and maps (EXR float, 16-bit PNG). Subimages and channel
# names need OpenImageIO directly, privately.
target_sources(texsketch_document PRIVATE
    ExportTypes.h
    FlattenedExport.h FlattenedExport.cpp
    ImageConvert.h ImageConvert.cpp
    ImageEncoder.h ImageEncoder.cpp
    LayeredExport.h LayeredExport.cpp
    MapExport.h MapExport.cpp)
target_link_libraries(texsketch_document PRIVATE OpenImageIO::OpenImageIO)
