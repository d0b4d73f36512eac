target_sources(texsketch_document PRIVATE
    ProjectFile.h
    TskFile.h TskFile.cpp)
