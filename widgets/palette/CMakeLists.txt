target_sources(texsketch_widgets PRIVATE
    ShapePalettes.h ShapePalettes.cpp
    PalettePanel.h PalettePanel.cpp)
