target_sources(texsketch_core PRIVATE
    AtomicFile.h AtomicFile.cpp
    AtomicFileProxy.h
    FileLimits.h FileLimits.cpp
    ImageBuffer.h ImageBuffer.cpp
    ImageIO.h ImageIO.cpp)
