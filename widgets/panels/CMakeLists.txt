target_sources(texsketch_widgets PRIVATE
    RegionsPanel.h RegionsPanel.cpp)
