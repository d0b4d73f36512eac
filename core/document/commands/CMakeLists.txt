target_sources(texsketch_document PRIVATE
    CommandIds.h
    SetRegionValue.h
    RegionCommands.h RegionCommands.cpp
    TextureCommands.h TextureCommands.cpp
    UndoBudget.h UndoBudget.cpp)
