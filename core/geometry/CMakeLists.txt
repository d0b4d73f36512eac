target_sources(texsketch_core PRIVATE
    RegionGrid.h RegionGrid.cpp)
