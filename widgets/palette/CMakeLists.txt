target_sources(texsketch_widgets PRIVATE
    ShapePalettes.h ShapePalettes.cpp ShapePalettes_Gestures.cpp ShapePalettes_Paint.cpp ShapePalettesDetail.h
    PartnerPathTool.h PartnerPathTool.cpp PlacementTool.h PlacementTool.cpp
    PalettePanel.h PalettePanel.cpp)
