target_sources(texsketch_core PRIVATE
    Vec2.h
    Expected.h
    Project.h Project.cpp
    RegionParts.h
    RegionDiff.h RegionDiff.cpp)
