target_sources(texsketch_core PRIVATE
    RegionConstraints.h RegionConstraints.cpp
    RegionPipeline.h RegionPipeline.cpp)
