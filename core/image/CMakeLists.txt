target_sources(texsketch_core PRIVATE
    ImageBuffer.h ImageBuffer.cpp
    ImageIO.h ImageIO.cpp)
