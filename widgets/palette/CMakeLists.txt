target_sources(texsketch_widgets PRIVATE
    ShapePalettes.h ShapePalettes.cpp ShapePalettes_Gestures.cpp ShapePalettes_Paint.cpp ShapePalettesDetail.h
    PalettePanel.h PalettePanel.cpp)
