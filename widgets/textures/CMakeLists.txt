target_sources(texsketch_widgets PRIVATE
    TexturePanel.h TexturePanel.cpp
    TexturePointView.h TexturePointView.cpp)
