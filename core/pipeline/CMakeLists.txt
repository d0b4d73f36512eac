target_sources(texsketch_core PRIVATE
    RegionPipeline.h RegionPipeline.cpp
    ProjectRenderer.h ProjectRenderer.cpp)
