target_sources(texsketch_widgets PRIVATE
    NormalFieldImage.h NormalFieldImage.cpp
    LightControl.h LightControl.cpp
    DistortionImage.h DistortionImage.cpp)
