target_sources(texsketch_core PRIVATE
    RegionPipeline.h RegionPipeline.cpp
    RegionPreview.h RegionPreview.cpp
    ProjectRenderer.h ProjectRenderer.cpp)
