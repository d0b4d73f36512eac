target_sources(texsketch_widgets PRIVATE
    RegionsPanel.h RegionsPanel.cpp
    TextureTransformPanel.h TextureTransformPanel.cpp
    DepthPanel.h DepthPanel.cpp)
