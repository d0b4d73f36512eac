# Edges of the photo: magnetic outlines and snapping (OpenCV in the .cpp files only).
target_sources(texsketch_core PRIVATE
    EdgeImage.h EdgeImage.cpp
    EdgeSnap.h EdgeSnap.cpp
    LiveWire.h LiveWire.cpp
    MagneticPath.h MagneticPath.cpp)
