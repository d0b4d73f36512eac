target_sources(texsketch_core PRIVATE
    Vec2.h
    Project.h Project.cpp)
