# Exports: flattened (PNG, JPEG, TIFF, EXR), layered (OpenRaster, Photoshop,
# layered TIFF, multi-part EXR) and maps (EXR float, 16-bit PNG). Subimages and
# channel names need OpenImageIO directly, TIFF page names and positions
# libtiff directly, both privately.
target_sources(texsketch_document PRIVATE
    ExportTypes.h
    FlattenedExport.h FlattenedExport.cpp
    ImageConvert.h ImageConvert.cpp
    ImageEncoder.h ImageEncoder.cpp
    LayeredExport.h LayeredExport.cpp
    LayeredTiffExport.h LayeredTiffExport.cpp
    PsdExport.h PsdExport.cpp
    MapExport.h MapExport.cpp)
target_link_libraries(texsketch_document PRIVATE OpenImageIO::OpenImageIO TIFF::TIFF)
