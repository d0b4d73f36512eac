target_sources(texsketch_core PRIVATE
    RegionPipeline.h RegionPipeline.cpp)
