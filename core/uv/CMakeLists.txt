# Texture coordinates (paper 4.3): link offsets, propagation, global least
# squares, distortion, and the affine texture transform.
target_sources(texsketch_core PRIVATE
    SurfaceCoords.h
    UvLinks.h UvLinks.cpp
    PropagateUv.h PropagateUv.cpp
    SolveUvGlobal.h SolveUvGlobal.cpp
    TextureTransform.h TextureTransform.cpp
    UvDistortion.h UvDistortion.cpp
    detail/UvReach.h detail/UvReach.cpp)
