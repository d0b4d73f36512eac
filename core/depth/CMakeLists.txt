# Depth from normals (paper 4.2), split gaps, perspective ratio (Eq. 3-4), and
# the link least-squares solver shared with core/uv. Eigen only in .cpp files.
target_sources(texsketch_core PRIVATE
    DepthMap.h
    detail/LargeBuffer.h detail/ParallelRows.h
    DepthIntegration.h DepthIntegration.cpp
    EstimateDepth.h EstimateDepth.cpp
    LinkPoissonSolver.h LinkPoissonSolver.cpp
    Perspective.h Perspective.cpp
    SplitGaps.h SplitGaps.cpp)
